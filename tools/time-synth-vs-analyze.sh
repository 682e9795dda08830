#!/usr/bin/env bash
# What the baked clip database buys: one `stepgraph analyze` of the shared takes against one
# `stepgraph synth` that reads only lookup.json and clips.bin. Runs each RUNS times (default 5)
# and prints the median wall time and peak memory of each, the size of clips.bin and how many
# VTK libraries the core CLI links (none: rendering is stepgraph-render's).
#
#   tools/time-synth-vs-analyze.sh [BUILD_DIR] [RUNS]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
runs="${2:-5}"
data="${STEPGRAPH_DATA:-$here/../shared/mocap}"
cli="$build/cli/stepgraph"
[ -x "$cli" ] || { echo "no $cli: build first (./dev build)" >&2; exit 2; }
[ -f "$data/MANIFEST.tsv" ] || { echo "no $data/MANIFEST.tsv (STEPGRAPH_DATA=DIR)" >&2; exit 2; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# Prints "seconds kilobytes" of one run of the command.
measure() {
  /usr/bin/time -f "%e %M" -o "$scratch/time" "$@" >"$scratch/stdout" 2>"$scratch/err" ||
    { cat "$scratch/err" >&2; exit 1; }
  cat "$scratch/time"
}
median() { sort -n | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }

analyze=("$cli" analyze "$data/MANIFEST.tsv" --out "$scratch/table")
synth=("$cli" synth --table "$scratch/table" --from walk --to run --v-from 1.2 --v-to 3.5
  --out "$scratch/s.bvh" --quiet)
for i in $(seq "$runs"); do measure "${analyze[@]}"; done >"$scratch/analyze"
takes="$(sed -n 's/^analysed \([0-9]*\) takes.*/\1/p' "$scratch/stdout")"
for i in $(seq "$runs"); do measure "${synth[@]}"; done >"$scratch/synth"
a_s="$(cut -d' ' -f1 "$scratch/analyze" | median)"
a_kb="$(cut -d' ' -f2 "$scratch/analyze" | median)"
s_s="$(cut -d' ' -f1 "$scratch/synth" | median)"
s_kb="$(cut -d' ' -f2 "$scratch/synth" | median)"
bytes="$(stat -L -c %s "$scratch/table/clips.bin")"
vtk="$(ldd "$cli" | grep -c vtk || true)"
echo "analyze ($takes takes, mirrors, 60 fps): median ${a_s} s, peak ${a_kb} KB over $runs runs"
echo "synth walk>run 1.2 -> 3.5 m/s from clips.bin: median ${s_s} s, peak ${s_kb} KB"
awk -v a="$a_s" -v s="$s_s" 'BEGIN { if (s > 0) printf "synth is %.1fx faster than analyze\n", a / s }'
echo "clips.bin: $bytes bytes; VTK libraries linked by stepgraph: $vtk"
