#!/usr/bin/env bash
# tools/scale-curve.sh and tools/plot-scale-curve.py (docs/performance.md, "Scale"): on a small
# manifest of shared takes repeated 1 and 3 times, the curve counts 3 times the takes at 3x and a
# clips.bin about 3 times the size (each repetition is a take of its own), and the figure drawn
# from that output holds one point per run and series, parses as SVG and rasterises.
#
#   tests/tools/scale-curve-test.sh BUILD_DIR
# Needs the shared takes (STEPGRAPH_DATA, default ../shared/mocap): without them it says so and
# passes, unless STEPGRAPH_REQUIRE_DATA=1. No timing is checked: the curve's figures are the
# performance doc's, measured by hand.
set -euo pipefail
build="$(realpath "${1:?usage: scale-curve-test.sh BUILD_DIR}")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
data="${STEPGRAPH_DATA:-$here/../shared/mocap}"
if [ ! -f "$data/MANIFEST.tsv" ]; then
  echo "scale-curve-test: no shared takes at $data" >&2
  [ "${STEPGRAPH_REQUIRE_DATA:-0}" = 1 ] && exit 1
  echo "scale-curve-test: skipped (set STEPGRAPH_DATA)"
  exit 0
fi
data="$(realpath "$data")"
work="$(mktemp -d "${TMPDIR:-/tmp}/stepgraph-scale-test.XXXXXX")"
trap 'rm -rf "$work"' EXIT

# Three takes with transitions, beside links to the shared folders (nothing copied).
mkdir "$work/small"
for entry in "$data"/*/; do ln -s "${entry%/}" "$work/small/$(basename "$entry")"; done
awk -F'\t' 'NR == 1 { print; next }
  $7 ~ /^(walk>run|stand>walk|run>stop)$/ && n < 3 { print; n++ }' "$data/MANIFEST.tsv" \
  >"$work/small/MANIFEST.tsv"
[ "$(wc -l <"$work/small/MANIFEST.tsv")" -eq 4 ] || {
  echo "FAIL: expected 3 transition takes in $data/MANIFEST.tsv" >&2
  exit 1
}

STEPGRAPH_DATA="$work/small" "$here/tools/scale-curve.sh" "$build" 1 3 >"$work/curve.txt"
cat "$work/curve.txt"
field() { awk -v label="$1" -v col="$2" '$1 == label { print $col }' "$work/curve.txt"; }
takes1="$(field 1x 2)"
takes3="$(field 3x 2)"
clips1="$(awk '$1 == "1x" { print $(NF - 1) }' "$work/curve.txt")"
clips3="$(awk '$1 == "3x" { print $(NF - 1) }' "$work/curve.txt")"
[ "$takes1" = 3 ] || { echo "FAIL: 1x analysed $takes1 takes, expected 3" >&2; exit 1; }
[ "$takes3" = 9 ] || { echo "FAIL: 3x analysed $takes3 takes, expected 9" >&2; exit 1; }
awk -v a="$clips1" -v b="$clips3" 'BEGIN { exit !(a > 0 && b > 2.5 * a && b < 3.5 * a) }' || {
  echo "FAIL: clips.bin $clips1 MiB at 1x and $clips3 MiB at 3x, expected about 3 times" >&2
  exit 1
}
grep -q '^1 thread ' "$work/curve.txt" && grep -q '^2 threads ' "$work/curve.txt" || {
  echo "FAIL: no thread rows" >&2
  exit 1
}

python3 "$here/tools/plot-scale-curve.py" "$work/curve.txt" "$work/curve.svg"
python3 - "$work/curve.svg" <<'PY'
import sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
circles = root.findall(".//{http://www.w3.org/2000/svg}circle")
# Two runs: CPU and wall in the time panel, peak RSS in the memory panel.
if len(circles) != 6:
    sys.exit(f"FAIL: {len(circles)} points in the figure, expected 6")
PY
if command -v rsvg-convert >/dev/null; then
  rsvg-convert -o "$work/curve.png" "$work/curve.svg"
  [ -s "$work/curve.png" ] || { echo "FAIL: the figure did not rasterise" >&2; exit 1; }
fi
# Fewer than two runs is refused with a message, not drawn.
printf '1x 3 takes wall 1 s cpu 1 s peak 10 MiB clips.bin 1 MiB\n' >"$work/one.txt"
if python3 "$here/tools/plot-scale-curve.py" "$work/one.txt" "$work/one.svg" 2>"$work/err"; then
  echo "FAIL: a one-run curve was drawn" >&2
  exit 1
fi
grep -q "fewer than two scale rows" "$work/err"
echo "scale-curve-test: ok"
