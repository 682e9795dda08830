#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (address + undefined-behaviour sanitizers, UBSan
# fatal) in a separate build folder, seeds each from the hostile-input corpus
# (tests/data/hostile), the repository's fixtures and the shared real takes (../shared/mocap,
# or STEPGRAPH_DATA), and runs each fuzzer for SECONDS, one after the other. Fails on any crash,
# sanitizer report, leak, timeout or out-of-memory.
#
#   tests/fuzz/run-fuzzers.sh [SECONDS] [FUZZER...]     (default 30 s; all ten fuzzers)
#     fuzzers: fuzz_bvh fuzz_asfamc fuzz_manifest fuzz_config fuzz_lookup fuzz_clipdb
#              fuzz_annotations fuzz_c3d fuzz_synthesis_report fuzz_take_records
# Environment: FUZZ_SECONDS (instead of the argument), FUZZ_BUILD_DIR (default build-fuzz),
# FUZZ_WORK_DIR (corpus and crash artifacts, default $FUZZ_BUILD_DIR/fuzz-work; the corpora
# grow from run to run), FUZZ_JOBS (build parallelism, default 2), STEPGRAPH_CLI (a stepgraph
# that analyses the lookup-table and clip-database seeds, default build/cli/stepgraph).
# Prints, per fuzzer, libFuzzer's final stats and the corpus size (files, bytes).
set -euo pipefail

seconds="${1:-${FUZZ_SECONDS:-30}}"
[ $# -gt 0 ] && shift
fuzzers=("$@")
[ ${#fuzzers[@]} -gt 0 ] ||
  fuzzers=(fuzz_bvh fuzz_asfamc fuzz_manifest fuzz_config fuzz_lookup fuzz_clipdb fuzz_annotations
    fuzz_c3d fuzz_synthesis_report fuzz_take_records)
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
work="${FUZZ_WORK_DIR:-$build/fuzz-work}"
jobs="${FUZZ_JOBS:-2}"
data="${STEPGRAPH_DATA:-$root/../shared/mocap}"
c3d_data="${STEPGRAPH_C3D_DATA:-$(dirname "$data")/c3d}"
hostile="$root/tests/data/hostile"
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
cmake --build "$build" -j "$jobs" --target "${fuzzers[@]}"

# Seeds, rebuilt every run (the corpora keep what the fuzzers found). Motion files: small files
# whole; real takes cut to their header and a few frames (libFuzzer works best on inputs of a
# few KiB) with the Frames: count fixed up, plus the cut-off originals. Only regular files are
# taken (a FIFO in a seed folder would block libFuzzer).
for kind in bvh asfamc manifest config lookup clipdb annotations c3d synthesis records; do
  rm -rf "$work/seeds-$kind"
  mkdir -p "$work/seeds-$kind" "$work/corpus-$kind"
done
mkdir -p "$work/artifacts"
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
done < <(find "${seed_dirs[@]}" -type f -name '*.bvh' -print0)
marker='%%AMC%%'
while IFS= read -r -d '' amc; do
  dir="$(dirname "$amc")"
  # The skeleton the reader would pair it with: NAME.asf for NAME_01.amc, else the first one.
  stem="$(basename "$amc" .amc)"
  asf="$dir/${stem%_*}.asf"
  [ -f "$asf" ] || asf="$(find "$dir" -maxdepth 1 -type f -name '*.asf' | sort | head -n 1)"
  [ -n "$asf" ] || continue
  n=$((n + 1))
  # Header lines and the first 2 frames (a frame starts at a line holding only a number).
  { cat "$asf"; echo "$marker"; awk '/^[0-9]+[ \t\r]*$/ { frames++ } frames > 2 { exit } { print }' "$amc"; } \
    >"$work/seeds-asfamc/take-$n.txt"
  cp "$asf" "$work/seeds-asfamc/skeleton-$n.asf"
done < <(find "${seed_dirs[@]}" -type f -name '*.amc' -print0)
while IFS= read -r -d '' f; do
  n=$((n + 1))
  head -c 16384 "$f" >"$work/seeds-manifest/manifest-$n.tsv"
done < <(find "${seed_dirs[@]}" -type f \( -name '*.tsv' \) -print0)
# C3D: the hostile battery whole, and the shared lab files cut to their header, parameters and
# the first 8 KiB of data (a few frames; the data start is header word 9, in the byte order of
# the processor byte of the parameter section).
for f in "$hostile/c3d/"*.c3d; do
  [ -f "$f" ] && cp "$f" "$work/seeds-c3d/"
done
if [ -d "$c3d_data" ] && command -v python3 >/dev/null; then
  while IFS= read -r -d '' f; do
    n=$((n + 1))
    python3 - "$f" "$work/seeds-c3d/lab-$n.c3d" <<'PY'
import sys
d = open(sys.argv[1], 'rb').read()
big = len(d) > 515 and d[(max(d[0], 1) - 1) * 512 + 3] == 86
start = (d[16] << 8 | d[17]) if big else (d[17] << 8 | d[16])
open(sys.argv[2], 'wb').write(d[:max(start - 1, 1) * 512 + 8192])
PY
  done < <(find "$c3d_data" -type f -iname '*.c3d' -print0)
fi
# Annotations: the constructed files of tests/data/annotations.
for f in "$root/tests/data/annotations/"*.json; do
  [ -f "$f" ] && cp "$f" "$work/seeds-annotations/"
done
# Synthesis reports: the constructed one of tests/data/synthesis.
for f in "$root/tests/data/synthesis/"*.json; do
  [ -f "$f" ] && cp "$f" "$work/seeds-synthesis/"
done
for f in "$root/resources/config/"*.json "$hostile/configs/"*.json; do
  n=$((n + 1))
  [ -f "$f" ] && cp "$f" "$work/seeds-config/config-$n.json"
done
for f in "$hostile/tables/"*.json; do
  n=$((n + 1))
  [ -f "$f" ] && cp "$f" "$work/seeds-lookup/table-$n.json"
done
# A real table and clip databases when a stepgraph build is at hand: the analysis of one
# shared walk>run take (a 16 KiB table, a 270 KiB clips.bin, where the whole shared manifest
# gives 550 KiB and 22 MB), and of the same take without mirrored copies (a smaller
# clips.bin). The manifests name the shared takes by absolute path (--allow-outside-manifest).
cli="${STEPGRAPH_CLI:-$root/build/cli/stepgraph}"
if [ -x "$cli" ] && [ -f "$data/MANIFEST.tsv" ]; then
  mkdir -p "$work/real-table"
  awk -F'\t' -v data="$data" 'NR == 1 { print; next }
    $0 ~ /walk>run/ && !done { $1 = data "/" $1; print; done = 1 }' OFS='\t' \
    "$data/MANIFEST.tsv" >"$work/real-table/MANIFEST.tsv"
  if "$cli" analyze --allow-outside-manifest "$work/real-table/MANIFEST.tsv" \
    --out "$work/real-table/out" >/dev/null 2>&1; then
    cp "$work/real-table/out/lookup.json" "$work/seeds-lookup/real.json"
    cp "$work/real-table/out/clips.bin" "$work/seeds-clipdb/take.bin"
  fi
  # The same take without mirrored copies: a database of one copy per take.
  if "$cli" analyze --allow-outside-manifest --no-mirror "$work/real-table/MANIFEST.tsv" \
    --out "$work/real-table/short" >/dev/null 2>&1; then
    cp "$work/real-table/short/clips.bin" "$work/seeds-clipdb/short.bin"
  fi
  # A shard's per-take records of the same take (analyze --shard 0/1: docs/sharding.md).
  mkdir -p "$work/seeds-records"
  if "$cli" analyze --allow-outside-manifest --shard 0/1 "$work/real-table/MANIFEST.tsv" \
    --out "$work/real-table/shard" >/dev/null 2>&1; then
    cp "$work/real-table/shard/takes.bin" "$work/seeds-records/take.bin"
  fi
fi
if [ ${#fuzzers[@]} -gt 0 ] && printf '%s\n' "${fuzzers[@]}" | grep -qx fuzz_clipdb &&
  [ -z "$(ls -A "$work/seeds-clipdb")" ]; then
  echo "run-fuzzers: fuzz_clipdb needs a clips.bin seed: build stepgraph (build/cli/stepgraph," \
    "or STEPGRAPH_CLI) and give the shared takes (STEPGRAPH_DATA)" >&2
  exit 2
fi

status=0
run() {
  local name="$1" kind="$2" max_len="$3" dict="$4"
  echo "== $name: ${seconds}s"
  local extra=()
  [ -n "$dict" ] && extra+=(-dict="$root/tests/fuzz/$dict")
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb/-malloc_limit_mb: a small
  # input must not need gigabytes. Leak detection is on by default with ASan.
  if ! "$build/tests/fuzz/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -malloc_limit_mb=1024 -max_len="$max_len" -print_final_stats=1 "${extra[@]}" \
      -artifact_prefix="$work/artifacts/$name-" "$work/corpus-$kind" "$work/seeds-$kind"; then
    echo "run-fuzzers: $name FAILED (artifacts in $work/artifacts)" >&2
    status=1
  fi
  echo "run-fuzzers: $name corpus: $(find "$work/corpus-$kind" -type f | wc -l) files," \
    "$(du -sb "$work/corpus-$kind" | cut -f1) bytes"
}
for name in "${fuzzers[@]}"; do
  case "$name" in
    fuzz_bvh) run fuzz_bvh bvh 16384 "" ;;
    fuzz_asfamc) run fuzz_asfamc asfamc 16384 "" ;;
    fuzz_manifest) run fuzz_manifest manifest 16384 manifest.dict ;;
    fuzz_config) run fuzz_config config 16384 json.dict ;;
    fuzz_lookup) run fuzz_lookup lookup 65536 json.dict ;;
    fuzz_clipdb) run fuzz_clipdb clipdb 300000 "" ;;
    fuzz_annotations) run fuzz_annotations annotations 16384 json.dict ;;
    fuzz_c3d) run fuzz_c3d c3d 40000 "" ;;
    fuzz_synthesis_report) run fuzz_synthesis_report synthesis 16384 json.dict ;;
    fuzz_take_records) run fuzz_take_records records 65536 "" ;;
    *) echo "run-fuzzers: unknown fuzzer $name" >&2; exit 2 ;;
  esac
done
if [ "$status" -eq 0 ]; then
  echo "run-fuzzers: no crash, leak, timeout or out-of-memory in ${seconds}s per fuzzer"
fi
exit "$status"
