#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (address + undefined-behaviour sanitizers) in a
# separate build folder, seeds a corpus from tests/data and the shared real takes
# (../shared/mocap, or STEPGRAPH_DATA), and runs each
# fuzzer for N seconds. Fails on any crash, sanitizer report, leak, timeout or out-of-memory.
#
#   tests/fuzz/run-fuzzers.sh [SECONDS]        (default 30; or FUZZ_SECONDS)
# Environment: FUZZ_BUILD_DIR (default build-fuzz), FUZZ_WORK_DIR (corpus and crash
# artifacts, default $FUZZ_BUILD_DIR/fuzz-work), FUZZ_JOBS (build parallelism, default 2).
set -euo pipefail

seconds="${1:-${FUZZ_SECONDS:-30}}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
work="${FUZZ_WORK_DIR:-$build/fuzz-work}"
jobs="${FUZZ_JOBS:-2}"
data="${STEPGRAPH_DATA:-$root/../shared/mocap}"
seed_dirs=("$root/tests/data")
[ -d "$data" ] && seed_dirs+=("$data")

for tool in clang-14 clang++-14 cmake; do
  command -v "$tool" >/dev/null || { echo "run-fuzzers: $tool not found" >&2; exit 2; }
done
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DSTEPGRAPH_BUILD_FUZZ=ON \
  -DSTEPGRAPH_BUILD_GUI=OFF -DSTEPGRAPH_BUILD_TESTS=OFF -DSTEPGRAPH_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$jobs" --target fuzz_bvh fuzz_asfamc fuzz_annotations

# Seeds: small files whole; real takes cut to their header and a few frames (libFuzzer works
# best on inputs of a few KiB) with the Frames: count fixed up, plus the cut-off originals.
rm -rf "$work/seeds-bvh" "$work/seeds-asfamc"
mkdir -p "$work/seeds-bvh" "$work/seeds-asfamc" "$work/corpus-bvh" "$work/corpus-asfamc" \
  "$work/artifacts" "$work/corpus-annotations"
n=0
while IFS= read -r -d '' f; do
  n=$((n + 1))
  awk -v keep=4 '
    /^[ \t]*Frames:/ { print "Frames: " keep; next }
    seen_time && data >= keep { exit }
    seen_time { data++ }
    /^[ \t]*Frame Time:/ { seen_time = 1 }
    { print }' "$f" >"$work/seeds-bvh/cut-$n.bvh"
  head -c 3000 "$f" >"$work/seeds-bvh/head-$n.bvh"
done < <(find "${seed_dirs[@]}" -name '*.bvh' -print0)
marker='%%AMC%%'
while IFS= read -r -d '' amc; do
  dir="$(dirname "$amc")"
  asf="$(find "$dir" -maxdepth 1 -name '*.asf' | sort | head -n 1)"
  [ -n "$asf" ] || continue
  n=$((n + 1))
  # Header lines and the first 2 frames (a frame starts at a line holding only a number).
  { cat "$asf"; echo "$marker"; awk '/^[0-9]+[ \t\r]*$/ { frames++ } frames > 2 { exit } { print }' "$amc"; } \
    >"$work/seeds-asfamc/take-$n.txt"
  cp "$asf" "$work/seeds-asfamc/skeleton-$n.asf"
done < <(find "${seed_dirs[@]}" -name '*.amc' -print0)

status=0
run() {
  local name="$1" seeds="$2" corpus="$3"
  echo "== $name: ${seconds}s"
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb/-malloc_limit_mb: a small
  # input must not need gigabytes. Leak detection is on by default with ASan.
  if ! "$build/tests/fuzz/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -malloc_limit_mb=1024 -max_len=16384 -print_final_stats=1 \
      -artifact_prefix="$work/artifacts/$name-" "$corpus" "$seeds"; then
    echo "run-fuzzers: $name FAILED (artifacts in $work/artifacts)" >&2
    status=1
  fi
}
run fuzz_bvh "$work/seeds-bvh" "$work/corpus-bvh"
run fuzz_asfamc "$work/seeds-asfamc" "$work/corpus-asfamc"
run fuzz_annotations "$root/tests/data/annotations" "$work/corpus-annotations"
if [ "$status" -eq 0 ]; then
  echo "run-fuzzers: no crash, leak, timeout or out-of-memory in ${seconds}s per fuzzer"
fi
exit "$status"
