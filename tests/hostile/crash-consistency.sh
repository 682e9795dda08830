#!/usr/bin/env bash
# Crash consistency of analyze's output set (docs/reliability.md, "analyze writes one set"):
#   1. kill -9 at a random moment of `stepgraph analyze --out DIR` over a set, KILLS times: after
#      each, every file DIR/NAME must be the one DIR/outputs.json lists (the old set or the new,
#      never a mix), and what killed writers left must be cleaned by the next run;
#   2. `stepgraph synth` on DIR, READS times, while analyze rewrites DIR in a loop: no run may
#      fail for a mixed or stale set.
# Prints the counts and exits 1 when a set was mixed, a synth failed or leftovers remained.
#
#   tests/hostile/crash-consistency.sh STEPGRAPH [KILLS] [READS]      (defaults 100, 300)
# Needs the shared takes (STEPGRAPH_DATA, default ../shared/mocap; without them it says so and
# passes, unless STEPGRAPH_REQUIRE_DATA=1) and python3. ctest runs 30 kills and 60 reads
# (hostile.crash-consistency); docs/reliability.md has a run of the defaults.
set -uo pipefail
cli="$(realpath "${1:?usage: crash-consistency.sh STEPGRAPH [KILLS] [READS]}")"
kills="${2:-100}"
reads="${3:-300}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
data="${STEPGRAPH_DATA:-$here/../../../shared/mocap}"
if [ ! -f "$data/MANIFEST.tsv" ]; then
  echo "crash-consistency: no shared takes at $data" >&2
  [ "${STEPGRAPH_REQUIRE_DATA:-0}" = 1 ] && exit 1
  echo "crash-consistency: skipped (set STEPGRAPH_DATA)"
  exit 0
fi
work="$(mktemp -d "${TMPDIR:-/tmp}/stepgraph-crash.XXXXXX")"
trap 'rm -rf "$work"' EXIT
cd "$work"
# The first walk>run take of the shared manifest, through a link to the shared folder (some pairs
# of takes give a table that the reader refuses: a negative mean_steps_after, a bug of its own).
ln -s "$(realpath "$data")" mocap
awk -F'\t' 'NR == 1 { print; next }
  $0 ~ /walk>run/ && n < 1 { $1 = "mocap/" $1; print; n++ }' OFS='\t' "$data/MANIFEST.tsv" >m.tsv
analyze() { "$cli" analyze m.tsv --out out "$@" >/dev/null 2>&1; }
# The set as readers see it: every DIR/NAME as its outputs.json lists it (size and FNV-1a).
check() {
  python3 - "$1" <<'PY'
import json, os, sys
d = sys.argv[1]
def fnv(b):
    h = 0xcbf29ce484222325
    for c in b:
        h = ((h ^ c) * 0x100000001b3) & 0xffffffffffffffff
    return '%016x' % h
try:
    m = json.load(open(os.path.join(d, 'outputs.json')))
    for f in m['files']:
        b = open(os.path.join(d, f['name']), 'rb').read()
        if len(b) != f['bytes'] or fnv(b) != f['hash']:
            print('mixed: ' + f['name']); sys.exit(1)
except (OSError, ValueError, KeyError) as e:
    print('unreadable: %s' % e); sys.exit(1)
PY
}
analyze || { echo "crash-consistency: the first analyze failed" >&2; exit 2; }
start=$(date +%s%N)
analyze --no-mirror
duration_ms=$((($(date +%s%N) - start) / 1000000))
mixed=0
for i in $(seq "$kills"); do
  # Alternate the options so that the two sets differ in every file; kill within the run.
  if [ $((i % 2)) -eq 0 ]; then opts=(--no-mirror); else opts=(); fi
  "$cli" analyze m.tsv --out out "${opts[@]}" >/dev/null 2>&1 &
  pid=$!
  sleep "$(awk -v d="$duration_ms" -v r="$RANDOM" 'BEGIN { printf "%.3f", d * (r / 32767.0) / 1000 }')"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  check out >/dev/null || mixed=$((mixed + 1))
done
before_clean=$(find out -name '*.tmp-*' | wc -l)
# Folders of sets killed before their switch (the current and the previous one are kept).
stray=$(($(find out/.stepgraph/sets -mindepth 1 -maxdepth 1 -type d 2>/dev/null | wc -l) - 2))
[ "$stray" -ge 0 ] || stray=0
analyze
left=$(find out -name '*.tmp-*' | wc -l)
sets=$(find out/.stepgraph/sets -mindepth 1 -maxdepth 1 -type d 2>/dev/null | wc -l)
echo "crash-consistency: kill -9 during analyze: $mixed mixed sets of $kills" \
  "(analyze takes ${duration_ms} ms; $before_clean temporary files and $stray unfinished set" \
  "folders left by the killed runs; $left temporaries after the next run, $sets set folders kept)"
# Readers during rewrites.
( for _ in $(seq 1000); do analyze; analyze --no-mirror; done ) &
writer=$!
failed=0
for _ in $(seq "$reads"); do
  "$cli" synth --table out --from walk --to run --v-from 1.3 --v-to 3 --clamp -q \
    --out synth.bvh >/dev/null 2>synth.err || { failed=$((failed + 1)); head -c 300 synth.err >&2; }
done
kill "$writer" 2>/dev/null
wait "$writer" 2>/dev/null
echo "crash-consistency: synth while analyze rewrites: $failed failed of $reads"
[ "$mixed" -eq 0 ] && [ "$failed" -eq 0 ] && [ "$left" -eq 0 ] && [ "$sets" -le 2 ]
