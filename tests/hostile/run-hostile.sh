#!/usr/bin/env bash
# Runs every stepgraph command on every file of the hostile-input corpus (make-corpus.sh) and
# checks what each run promises (docs/reliability.md):
#   * the exit code is 1 or 2 (0 only where EXPECT.tsv says the input is acceptable), never a
#     signal, an abort or a sanitizer report;
#   * a failing run names the file on stderr, in at most 64 KiB of messages, and without the
#     last-resort "internal error" (that would be an exception the command did not expect);
#   * JSON on stdout (--json) parses and is valid UTF-8;
#   * each run stays under the memory bound (ulimit -v, and the peak RSS where /usr/bin/time
#     can measure it) and the time bound.
#
#   tests/hostile/run-hostile.sh STEPGRAPH [--asan] [--work DIR] [--keep]
# With the shared takes (STEPGRAPH_DATA, default ../shared/mocap) it also damages a real clip
# database in every way synth could meet it.
# --asan: the binary has ASan+UBSan: no ulimit -v (ASan reserves terabytes of address space),
#         so the memory bound is the peak RSS alone (ASan's shadow memory included: the largest
#         run took 644 MiB, of 1024 under ASan, on 2026-12-25); sanitizer reports fail the run
#         (halt_on_error=1). The time bound is the same (the slowest run took 0.9 s).
# Environment: HOSTILE_MEMORY_MB (default 512; 1024 with --asan), HOSTILE_SECONDS (default 10), STEPGRAPH_DATA.
# Exit 0 when every check passes; the failures are listed otherwise.
set -uo pipefail

cli="${1:?usage: run-hostile.sh STEPGRAPH [--asan] [--work DIR] [--keep]}"
cli="$(realpath "$cli")"
shift
asan=0
keep=0
work=""
while [ $# -gt 0 ]; do
  case "$1" in
    --asan) asan=1 ;;
    --keep) keep=1 ;;
    --work) work="$2"; shift ;;
    *) echo "run-hostile: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
[ -n "$work" ] || work="$(mktemp -d "${TMPDIR:-/tmp}/stepgraph-hostile.XXXXXX")"
# Under ASan the peak RSS includes its shadow memory and freed-memory quarantine, about 2x a
# release run's (the 3 MB annotations file: 644 MiB under ASan on 2026-12-25, within 512 in
# Release), so the sanitized run's bound is 1024 MiB unless given.
if [ "$asan" -eq 1 ]; then
  memory_mb="${HOSTILE_MEMORY_MB:-1024}"
else
  memory_mb="${HOSTILE_MEMORY_MB:-512}"
fi
seconds="${HOSTILE_SECONDS:-10}"
export ASAN_OPTIONS="halt_on_error=1:exitcode=99:detect_leaks=1:allocator_may_return_null=0"
export UBSAN_OPTIONS="halt_on_error=1:exitcode=98:print_stacktrace=1"
export LSAN_OPTIONS="exitcode=97"
unset DISPLAY  # render checks its inputs before it needs a display

"$here/make-corpus.sh" "$work/corpus" >/dev/null || { echo "run-hostile: make-corpus failed" >&2; exit 1; }
cd "$work/corpus"
mkdir -p out db
timer=""
[ -x /usr/bin/time ] && timer=/usr/bin/time
if [ "$asan" -eq 1 ] && [ -z "$timer" ]; then
  # Without ulimit -v the peak RSS is the only memory bound: no run may go unmeasured.
  echo "run-hostile: --asan needs /usr/bin/time (Debian package time) to bound memory" >&2
  exit 2
fi
have_python=0
command -v python3 >/dev/null && have_python=1
have_render=1
"$cli" render bars --help >/dev/null 2>&1 || have_render=0

# Expectations: "FILE<TAB>COMMAND<TAB>ok|any" (ok: must exit 0; any: 0, 1 or 2). Everything
# else must exit 1 or 2.
declare -A expect
while IFS=$'\t' read -r file command what; do
  case "$file" in ''|'#'*) continue ;; esac
  expect["$file|$command"]="$what"
done <"$root/tests/data/hostile/EXPECT.tsv"

failures=0
runs=0
max_rss_kb=0
max_rss_run=""
max_seconds=0
max_seconds_run=""
fail() {
  failures=$((failures + 1))
  echo "FAIL $1" >&2
}

# run NAME FILE COMMAND ARGS...: one run of the CLI with its checks. NAME keys EXPECT.tsv, FILE
# must be named by a failing run.
run() {
  local name="$1" file="$2" command="$3"
  shift 3
  runs=$((runs + 1))
  local out="out/stdout" err="out/stderr" stats="out/time"
  rm -f "$stats"
  local start end
  start=$(date +%s%N)
  (
    [ "$asan" -eq 1 ] || ulimit -v $((memory_mb * 1024))
    if [ -n "$timer" ]; then
      exec timeout -s KILL "$seconds" "$timer" -f '%M' -o "$stats" "$cli" "$@"
    else
      exec timeout -s KILL "$seconds" "$cli" "$@"
    fi
  ) </dev/null >"$out" 2>"$err"
  local code=$?
  end=$(date +%s%N)
  local elapsed_ms=$(((end - start) / 1000000))
  local label="$command $file (stepgraph $*)"
  if [ "$elapsed_ms" -gt "$max_seconds" ]; then
    max_seconds=$elapsed_ms
    max_seconds_run="$label"
  fi
  if [ -s "$stats" ]; then
    local rss
    rss=$(tail -n 1 "$stats")
    if [[ "$rss" =~ ^[0-9]+$ ]]; then
      if [ "$rss" -gt "$max_rss_kb" ]; then
        max_rss_kb=$rss
        max_rss_run="$label"
      fi
      [ "$rss" -le $((memory_mb * 1024)) ] ||
        fail "$label: peak RSS $((rss / 1024)) MiB > $memory_mb MiB"
    fi
  fi
  local what="${expect["$name|$command"]:-fail}"
  if [ "$code" -eq 137 ] || [ "$code" -eq 124 ]; then
    fail "$label: killed after ${seconds}s (hang or runaway)"
    return
  fi
  if [ "$code" -ge 97 ] || grep -q -e 'Sanitizer' -e 'runtime error:' "$err"; then
    fail "$label: exit $code, sanitizer report: $(grep -m1 -e Sanitizer -e 'runtime error' "$err")"
    return
  fi
  case "$what" in
    ok) [ "$code" -eq 0 ] || fail "$label: exit $code, expected 0: $(head -c 300 "$err")" ;;
    any) [ "$code" -le 2 ] || fail "$label: exit $code, expected 0, 1 or 2" ;;
    fail) [ "$code" -eq 1 ] || [ "$code" -eq 2 ] ||
      fail "$label: exit $code, expected 1 or 2: $(head -c 300 "$err")" ;;
  esac
  if [ "$code" -ne 0 ] && [ "$what" = fail ]; then
    # The file's name as given, or as messages print it (bytes that are not UTF-8 as \xNN).
    # (python3 only where the plain name is not found: one start-up per run would double the
    # corpus' time.)
    local base shown
    base="$(basename "$file")"
    if ! grep -qF -e "$base" "$err"; then
      shown="$base"
      if [ "$have_python" -eq 1 ]; then
        shown="$(python3 -c 'import sys
print(sys.argv[1].encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace"))' "$base")"
      fi
      grep -qF -e "$shown" "$err" ||
        fail "$label: exit $code without naming $file: $(head -c 300 "$err")"
    fi
  fi
  if grep -q 'internal error' "$err"; then
    fail "$label: the last-resort handler caught: $(grep -m1 'internal error' "$err" | head -c 300)"
  fi
  local err_bytes
  err_bytes=$(wc -c <"$err")
  [ "$err_bytes" -le 65536 ] || fail "$label: $err_bytes bytes of messages (expected at most 64 KiB)"
  if [ "$have_python" -eq 1 ] && [[ "$command" == *-json ]] && [ -s "$out" ]; then
    python3 -c 'import json,sys; json.loads(open(sys.argv[1],"rb").read().decode("utf-8"))' \
      "$out" 2>/dev/null || fail "$label: stdout is not valid UTF-8 JSON"
  fi
}

# The files: every regular file, FIFO and link of the corpus (EXPECT.tsv and README excluded).
mapfile -t files < <(find bvh asfamc c3d manifests configs tables overlays generated cycle \
  \( -type f -o -type p -o -type l \) ! -name '*.md' | LC_ALL=C sort)
# A one-row manifest per file (the file as a take), and a base dataset for the config runs. In
# the corpus' own folder: a manifest names files below its folder (rows leaving it are refused,
# manifests/rows-outside-the-folder.tsv).
n=0
for f in "${files[@]}"; do
  n=$((n + 1))
  printf 'file\tactions\n%s\twalk>run\n' "$f" >"row-$n.tsv"
done
printf 'file\tactions\nbvh/latin1-joint-names.bvh\twalk>run\n' >row-base.tsv

n=0
for f in "${files[@]}"; do
  n=$((n + 1))
  row="row-$n.tsv"
  run "$f" "$f" inspect inspect "$f"
  run "$f" "$f" inspect-json inspect --json "$f"
  run "$f" "$f" analyze analyze "$f" --out out/a
  run "$f" "$f" analyze-json analyze --json "$row" --out out/b
  run "$f" "$f" analyze-config analyze row-base.tsv --config "$f" --out out/c
  case "$f" in configs/*) run "$f" "$f" print-config analyze --print-config --config "$f" ;; esac
  run "$f" "$f" synth synth --table "$f" --from walk --to run --v-from 1.2 --v-to 3 \
    --out out/s.bvh --report out/s.json
  run "$f" "$f" evaluate evaluate "$row" --out out/e.md --json out/e.json
  if [ "$have_render" -eq 1 ]; then
    run "$f" "$f" render-bars render bars --table "$f" --from walk --to run --out out/r.png
    run "$f" "$f" render-bands render bands --table tables/valid.json --from walk --to run \
      --overlay "$f" --out out/r.svg
    run "$f" "$f" render-skeleton render skeleton "$f" --out out/k.png
  fi
done

# A shard folder (docs/sharding.md) whose records or manifest is each file: merge refuses it,
# naming the file, whatever its bytes. The base shard is a real one of the base dataset.
"$cli" analyze row-base.tsv --shard 0/1 --out shard-base >/dev/null 2>&1 ||
  fail "analyze --shard 0/1 row-base.tsv: exit $?"
for f in "${files[@]}"; do
  [ -f "$f" ] && [ ! -L "$f" ] || continue
  for part in takes.bin shard.json; do
    rm -rf shard-x
    cp -rL shard-base shard-x
    rm -rf shard-x/.stepgraph shard-x/outputs.json
    cp "$f" "shard-x/$part"
    run "$f" "shard-x/$part" "merge-${part%%.*}" merge shard-x --out out/m
  done
done

# Outputs that would destroy an input: refused, and the input left intact.
cp tables/valid.json out/table.json
before="$(cksum <out/table.json)"
run out/table.json out/table.json out-is-table synth --table out/table.json --from walk --to run \
  --v-from 1.2 --v-to 3 --out out/table.json
run out/table.json out/s.bvh report-is-out synth --table out/table.json --from walk --to run \
  --v-from 1.2 --v-to 3 --out out/s.bvh --report out/s.bvh
cp row-base.tsv out/manifest.tsv
run out/manifest.tsv out/manifest.tsv evaluate-out-is-manifest evaluate out/manifest.tsv \
  --out out/manifest.tsv
[ "$(cksum <out/table.json)" = "$before" ] || fail "synth --out TABLE changed the table"
cmp -s out/manifest.tsv row-base.tsv || fail "evaluate --out MANIFEST changed the manifest"
# A folder with a symlink cycle: its one take is listed once.
run cycle cycle cycle-once analyze --json cycle --out out/cycle
if [ "$have_python" -eq 1 ]; then
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["takes_loaded"] == 1 else 1)' \
    out/stdout 2>/dev/null || fail "cycle: expected the take once (takes_loaded 1): $(head -c 200 out/stdout)"
fi
# Issue 25: the special folder's reproducers, each run as its fault needs.
# JSON of 3 MB (120,000 annotated takes beside a manifest) and a key of 3 MB: read in linear
# time, told in a bounded message.
run special/annotations-3mb special/annotations-3mb/MANIFEST.tsv annotations-3mb \
  analyze special/annotations-3mb/MANIFEST.tsv --out out/an
run special/annotations-3mb-key special/annotations-3mb-key/MANIFEST.tsv annotations-3mb-key \
  analyze special/annotations-3mb-key/MANIFEST.tsv --out out/an
run special/annotations-3mb-key special/annotations-3mb-key/annotations.json annotate-3mb-key \
  annotate check special/annotations-3mb-key/annotations.json special/annotations-3mb-key/MANIFEST.tsv
# 10,000 takes: the run's memory bound stops it with a message, before the system does.
run special/many-takes special/many-takes/MANIFEST.tsv many-takes-bounded \
  analyze special/many-takes/MANIFEST.tsv --out out/mt --limit memory_bytes=24M
grep -q 'more than the run may use' out/stderr ||
  fail "many-takes: expected the memory bound's message: $(head -c 300 out/stderr)"
# 9,990 joints within every per-file limit: inspect --contacts refused by the run's memory bound
# (the same bound under --asan, where ulimit -v cannot apply) instead of reaching 1 GB.
run special/wide-9990-joints-470-frames.bvh special/wide-9990-joints-470-frames.bvh wide-contacts \
  inspect --contacts --limit memory_bytes=400M special/wide-9990-joints-470-frames.bvh
# Folder mode: a take whose path is longer than PATH_MAX is listed as a failure, not skipped.
run special/long-path special/long-path long-path analyze --json special/long-path --out out/lp
grep -q "longer than the system's PATH_MAX" out/stdout ||
  fail "long-path: expected the take beyond PATH_MAX among the load failures: $(head -c 300 out/stdout)"
# A take linked to /proc/self/environ: refused, and the environment never printed.
export HOSTILE_SECRET=leaked
for env in generated/env.bvh generated/env.c3d; do
  run "$env" "$env" env-proc inspect "$env"
  grep -q 'HOSTILE_SECRET' out/stderr out/stdout && fail "$env: the environment was printed"
  grep -q 'is a file of /proc' out/stderr || fail "$env: expected the /proc refusal: $(head -c 300 out/stderr)"
done
unset HOSTILE_SECRET

# With the joints and depth limits raised, 100,000 nested joints print linearly (not 10 GB).
run generated/deep-100k-joints.bvh generated/deep-100k-joints.bvh inspect-raised \
  inspect --limit joints=200000 --limit depth=200000 generated/deep-100k-joints.bvh
printed=$(wc -c <out/stdout)
[ "$printed" -le 50000000 ] || fail "inspect of 100,000 nested joints printed $printed bytes"

# The clip database synth reads beside its table (clips.bin): a real set analysed from one
# shared walk>run take, then copies of it with the database missing, cut short, with a byte
# flipped in its header or in a take's block, replaced by random bytes, a FIFO or /dev/zero,
# or left beside an edited table (stale). Each synth names clips.bin and exits 1.
data="${STEPGRAPH_DATA:-$root/../shared/mocap}"
if [ -f "$data/MANIFEST.tsv" ]; then
  awk -F'\t' -v data="$data" 'NR == 1 { print; next }
    $0 ~ /walk>run/ && !done { $1 = data "/" $1; print; done = 1 }' OFS='\t' \
    "$data/MANIFEST.tsv" >row-real.tsv
  if "$cli" analyze --allow-outside-manifest row-real.tsv --out db/good >/dev/null 2>&1 &&
    [ -f db/good/clips.bin ]; then
    size=$(wc -c <db/good/clips.bin)
    variant() {
      rm -rf "db/$1"
      mkdir -p "db/$1"
      cp db/good/lookup.json "db/$1/lookup.json"
    }
    flip() { printf '\377' | dd of="$1" bs=1 seek="$2" conv=notrunc status=none; }
    variant missing
    variant truncated && head -c $((size / 2)) db/good/clips.bin >db/truncated/clips.bin
    variant header-flipped && cp db/good/clips.bin db/header-flipped/ && flip db/header-flipped/clips.bin 40
    variant block-flipped && cp db/good/clips.bin db/block-flipped/ && flip db/block-flipped/clips.bin $((size / 2))
    variant garbage && head -c "$size" /dev/urandom >db/garbage/clips.bin
    variant fifo && mkfifo db/fifo/clips.bin
    variant dev-zero && ln -s /dev/zero db/dev-zero/clips.bin
    variant stale && cp db/good/clips.bin db/stale/ &&
      sed -i -e '0,/"end_frame": \([0-9]*\)/s//"end_frame": 99\1/' db/stale/lookup.json
    for v in missing truncated header-flipped block-flipped garbage fifo dev-zero stale; do
      run "db/$v/clips.bin" "db/$v/clips.bin" synth-clip-database synth --table "db/$v" \
        --from walk --to run --v-from 1.3 --v-to 3.6 --clamp --out out/db.bvh
    done
    # The intact set synthesises (the variants fail for their database, not for the request).
    run db/good/clips.bin db/good/clips.bin synth-clip-database-intact synth --table db/good \
      --from walk --to run --v-from 1.3 --v-to 3.6 --clamp --out out/db.bvh
    # A take block crafted to declare millions of frames of constant joints, its checksums
    # recomputed (FNV-1a stops accidents, not this): refused before it is allocated.
    if [ "$have_python" -eq 1 ]; then
      for frames in 1600000 10000000; do
        rm -rf "db/crafted-$frames" && mkdir -p "db/crafted-$frames"
        if python3 "$here/craft-clipdb.py" db/good "db/crafted-$frames" "$frames"; then
          run "db/crafted-$frames/clips.bin" "db/crafted-$frames/clips.bin" synth-clip-database \
            synth --table "db/crafted-$frames" --from walk --to run --v-from 1.3 --v-to 3.6 \
            --clamp --out out/db.bvh
          grep -q -e 'frames is too long' -e 'is too large' out/stderr ||
            fail "crafted clips.bin ($frames frames): expected a limit refusal: $(head -c 300 out/stderr)"
        else
          fail "craft-clipdb.py could not craft a $frames-frame block from db/good"
        fi
      done
    fi
    # Links another user planted where a root run writes (root only: links are given away):
    # refused (synth --out) or replaced by the set's own links (analyze --out), the file they
    # name untouched.
    if [ "$(id -u)" -eq 0 ]; then
      mkdir -p out/shared
      printf 'secret' >out/root-only.bvh
      chmod 600 out/root-only.bvh
      ln -sf "$PWD/out/root-only.bvh" out/shared/report.md
      ln -sf "$PWD/out/root-only.bvh" out/shared/result.bvh
      chown -h 12345:12345 out/shared/report.md out/shared/result.bvh
      run out/shared/result.bvh out/shared/result.bvh foreign-link synth --table db/good \
        --from walk --to run --v-from 1.3 --v-to 3.6 --clamp --out out/shared/result.bvh
      run out/shared row-real.tsv foreign-link-set analyze --allow-outside-manifest row-real.tsv \
        --out out/shared
      [ "$(cat out/root-only.bvh)" = secret ] || fail "a planted link was written through"
    fi
  else
    fail "analyze of one shared take (rows/real.tsv) failed: no clip database to damage"
  fi
elif [ "${STEPGRAPH_REQUIRE_DATA:-0}" = 1 ]; then
  fail "no shared takes at $data (STEPGRAPH_REQUIRE_DATA=1): the clip database runs need them"
fi

echo "run-hostile: $runs runs on ${#files[@]} files, $failures failures"
echo "run-hostile: slowest run $((max_seconds / 1000)).$(printf '%03d' $((max_seconds % 1000))) s: $max_seconds_run"
[ -n "$timer" ] && echo "run-hostile: largest peak RSS $((max_rss_kb / 1024)) MiB: $max_rss_run"
if [ "$keep" -eq 0 ] && [ "$failures" -eq 0 ]; then rm -rf "$work"; fi
[ "$failures" -eq 0 ]
