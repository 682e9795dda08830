#!/usr/bin/env bash
# Byte-for-byte comparison of what two builds write on the shared takes: analyze, synth,
# evaluate and render, run the same way from the same relative paths. Used to show that a
# refactoring changes no output (docs/architecture.md, "Proving a refactoring").
#
#   tools/compare-outputs.sh BASE_REV|BASE_BUILD_DIR [NEW_BUILD_DIR]
#
# BASE_REV is built once in a git worktree under ${COMPARE_WORK:-/tmp/stepgraph-compare}
# (Release, no tests or benchmarks); a BASE_BUILD_DIR (a build folder holding cli/stepgraph,
# e.g. of a worktree at the base commit) is used as it is. NEW_BUILD_DIR defaults to ./build.
# A build without stepgraph-render (-DSTEPGRAPH_BUILD_GUI=OFF) writes no figures: the render
# outputs are then listed as only in the other build. Volatile fields are
# normalised before comparing (creation times, durations, the command's own timing lines), and
# the fields the comparison is told to ignore with IGNORE_JSON_KEYS (comma-separated, default:
# the lookup table's provenance parameters and the clip database reference, which a refactoring
# may rename or add). Exit 0 when every output matches.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
base_rev="${1:?usage: tools/compare-outputs.sh BASE_REV|BASE_BUILD_DIR [NEW_BUILD_DIR]}"
new_build="$(realpath "${2:-$here/build}")"
work="${COMPARE_WORK:-/tmp/stepgraph-compare}"
data="$(realpath "${STEPGRAPH_DATA:-$here/../shared/mocap}")"
ignore="${IGNORE_JSON_KEYS:-provenance.parameters,provenance.clip_database,clip_database}"
mkdir -p "$work"
if [ -x "$base_rev/cli/stepgraph" ]; then
  base_build="$(realpath "$base_rev")"
else
  sha="$(git -C "$here" rev-parse "$base_rev")"
  base_src="$work/src-$sha"
  base_build="$work/build-$sha"
fi
if [ ! -x "$base_build/cli/stepgraph" ]; then
  rm -rf "$base_src"
  git -C "$here" worktree add --detach "$base_src" "$sha" >/dev/null
  cmake -S "$base_src" -B "$base_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DSTEPGRAPH_BUILD_TESTS=OFF -DSTEPGRAPH_BUILD_BENCH=OFF "-DSTEPGRAPH_DATA_DIR=$data" >/dev/null
  cmake --build "$base_build" -j "${STEPGRAPH_JOBS:-2}"
fi

display=()
if [ -z "${DISPLAY:-}" ]; then display=(xvfb-run -a -s "-screen 0 1280x1024x24"); fi

# The same commands for both builds, from inside a fresh folder (relative paths only, so the
# paths written into the outputs agree).
run_all() {
  local build="$1" out="$2"
  rm -rf "$out"
  mkdir -p "$out"
  cd "$out"
  ln -s "$data" mocap
  local cli="$build/cli/stepgraph"
  "$cli" analyze mocap/MANIFEST.tsv --out analysis >analyze.out 2>&1
  for req in "walk run 1.3 3.8" "stand walk 0 1.3" "walk stop 1.2 0.1" "run stop 4.0 0" \
             "stand run 0 3.8" "run walk 3.8 1.2" "stairs_up stairs_down 0.35 0.3" \
             "jump run 2.8 3.0" "run stand 3.8 0"; do
    set -- $req
    "$cli" synth --table analysis --from "$1" --to "$2" --v-from "$3" --v-to "$4" --clamp \
      --out "synth_$1_$2.bvh" --report "synth_$1_$2.json" >"synth_$1_$2.out" 2>&1 || true
  done
  "$cli" evaluate mocap/MANIFEST.tsv --out evaluation.md --json evaluation.json >evaluate.out 2>&1
  # A build without the renderer (-DSTEPGRAPH_BUILD_GUI=OFF) fails these and writes no figure:
  # the comparison then lists the figures as only in the other build.
  "${display[@]}" "$cli" render bars --table analysis --from walk --to run --out bars.png \
    >render.out 2>&1 || true
  "${display[@]}" "$cli" render bands --table analysis --from run --to stop --out bands.svg \
    >>render.out 2>&1 || true
  "${display[@]}" "$cli" render bands --table analysis --from walk --to run \
    --overlay synth_walk_run.json --out bands_overlay.png >>render.out 2>&1 || true
  "${display[@]}" "$cli" render skeleton mocap/cmu_asfamc/127/127_04.amc --frame 220 \
    --out skeleton.png >>render.out 2>&1 || true
  cd - >/dev/null
}

# Both run in the same folder, then move aside: clips.bin records each take's absolute path, so
# two folder names of different lengths would differ in every block.
rm -rf "$work/out-base" "$work/out-new"
run_all "$base_build" "$work/out"
mv "$work/out" "$work/out-base"
run_all "$new_build" "$work/out"
mv "$work/out" "$work/out-new"

python3 - "$work/out-base" "$work/out-new" "$ignore" <<'PY'
import json, os, re, sys
base, new, ignore = sys.argv[1], sys.argv[2], [k for k in sys.argv[3].split(',') if k]
volatile_lines = re.compile(r'^(- software: .*created|- analysis time|- load time|Generated |'
                            r'counted \d+ of \d+ .* in [0-9.]+ s|analysed \d+ takes)')
volatile_keys = {'created_utc', 'milliseconds', 'seconds', 'generated_utc'}
def drop(obj, path=''):
    if isinstance(obj, dict):
        return {k: drop(v, path + '.' + k if path else k) for k, v in obj.items()
                if k not in volatile_keys and (path + '.' + k if path else k) not in ignore}
    if isinstance(obj, list):
        return [drop(v, path) for v in obj]
    return obj
def normal(path):
    data = open(path, 'rb').read()
    if path.endswith('outputs.json'):
        # The set's list hashes each file as written; a file with a creation time or a duration
        # in it (lookup.json, report.md) is compared itself, normalised, so its hash and size
        # here say nothing more.
        doc = json.loads(data)
        for f in doc.get('files', []):
            if f.get('name', '').endswith(('.json', '.md')):
                f.pop('hash', None)
                f.pop('bytes', None)
        return json.dumps(drop(doc), sort_keys=True).encode()
    if path.endswith('.json'):
        return json.dumps(drop(json.loads(data)), sort_keys=True).encode()
    if path.endswith('.svg'):
        return re.sub(rb'CreationDate: [^\n]*', b'', data)
    if path.endswith(('.md', '.out')):
        out, timed = [], False
        for l in data.decode('utf-8', 'replace').splitlines():
            if l.startswith('#'):
                timed = l.startswith('## Motion quality')
            if volatile_lines.match(l):
                continue
            if timed and l.startswith('|'):
                l = l.rsplit('|', 2)[0]  # the per-synthesis time column
            out.append(l)
        return '\n'.join(out).encode()
    return data
names = set()
for root in (base, new):
    for d, _, files in os.walk(root):
        if os.path.islink(os.path.join(root, 'mocap')) and d.startswith(os.path.join(root, 'mocap')):
            continue
        for f in files:
            names.add(os.path.relpath(os.path.join(d, f), root))
# An output set's files are compared through its links (analysis/lookup.json ...); the set
# folders under .stepgraph/ are named by time and process, so differ by name alone.
names = sorted(n for n in names if not n.startswith('mocap/') and '/.stepgraph/' not in '/' + n)
bad = 0
for n in names:
    a, b = os.path.join(base, n), os.path.join(new, n)
    if not os.path.exists(a) or not os.path.exists(b):
        print(('only in new: ' if os.path.exists(b) else 'only in base: ') + n); continue
    if normal(a) == normal(b):
        print('same: ' + n)
    else:
        print('DIFFERS: ' + n); bad += 1
print(f'{len(names)} outputs, {bad} differ')
sys.exit(1 if bad else 0)
PY
