#!/usr/bin/env bash
# How `stepgraph analyze` scales with the corpus (docs/performance.md, "Scale"): the shared
# manifest repeated 1, 5, 20 and 100 times (tools/repeat-manifest.sh, the `repetition` column),
# each analysed once as a whole process with outputs written, no --limit. Prints per run the
# takes, wall and CPU seconds (user + system), peak RSS and the size of clips.bin; then the
# 1x manifest on 1 and on 2 threads.
#
#   tools/scale-curve.sh [BUILD_DIR] [FACTORS...]     (default factors: 1 5 20 100)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(realpath "${1:-$here/build}")"
shift || true
factors=("${@:-1 5 20 100}")
# shellcheck disable=SC2206
factors=(${factors[*]})
data="$(realpath "${STEPGRAPH_DATA:-$here/../shared/mocap}")"
cli="$build/cli/stepgraph"
[ -x "$cli" ] || { echo "no $cli: build first" >&2; exit 2; }
scratch="$(mktemp -d "${TMPDIR:-/tmp}/stepgraph-scale-XXXXXX")"
trap 'rm -rf "$scratch"' EXIT

run() {  # label manifest [analyze options...]
  local label="$1" manifest="$2"
  shift 2
  rm -rf "$scratch/out"
  /usr/bin/time -f "%e %U %S %M" -o "$scratch/time" "$cli" analyze "$manifest" --out "$scratch/out" \
    "$@" >"$scratch/summary" 2>"$scratch/err" || { cat "$scratch/err" >&2; exit 1; }
  read -r wall user sys rss <"$scratch/time"
  local takes clips
  takes=$(sed -n 's/^analysed \([0-9]*\) takes.*/\1/p' "$scratch/summary")
  clips=$(stat -L -c %s "$scratch/out/clips.bin")
  printf '%-10s %6d takes  wall %7.2f s  cpu %7.2f s  peak %6.0f MiB  clips.bin %7.1f MiB\n' \
    "$label" "$takes" "$wall" "$(echo "$user + $sys" | bc)" "$(echo "$rss / 1024" | bc -l)" \
    "$(echo "$clips / 1048576" | bc -l)"
}

for n in "${factors[@]}"; do
  "$here/tools/repeat-manifest.sh" "$n" "$data/MANIFEST.tsv" "$scratch/x$n" >/dev/null
  run "${n}x" "$scratch/x$n/MANIFEST.tsv"
done
"$here/tools/repeat-manifest.sh" 1 "$data/MANIFEST.tsv" "$scratch/t" >/dev/null
run "1 thread" "$scratch/t/MANIFEST.tsv" --threads 1
run "2 threads" "$scratch/t/MANIFEST.tsv" --threads 2
