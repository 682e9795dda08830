#!/usr/bin/env bash
# One process against 3 shards (xargs -P 3) and their merge on one corpus, in interleaved rounds
# (docs/performance.md, "Sharded analysis"), each round checking that the merged set is the
# one-process set (clips.bin, steps.csv, graphs.csv, gait.csv byte for byte).
#
#   S=STEPGRAPH M=MANIFEST W=WORKDIR [R=ROUNDS] tools/shard-round.sh
set -euo pipefail
S="$(realpath "${S:?}")"
M="$(realpath "${M:?}")"
W="${W:?}"
R="${R:-7}"
cd "$W"
now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
for r in $(seq 1 "$R"); do
  t0=$(now)
  "$S" analyze "$M" --out one >/dev/null
  t1=$(now)
  printf '%s\n' 0 1 2 | xargs -P 3 -I{} "$S" analyze "$M" --shard {}/3 --out shard-{} >/dev/null
  t2=$(now)
  "$S" merge shard-0 shard-1 shard-2 --out all >/dev/null
  t3=$(now)
  printf '%s\n' 0 1 2 |
    xargs -P 3 -I{} "$S" analyze "$M" --threads 1 --shard {}/3 --out shard-{} >/dev/null
  t4=$(now)
  for f in clips.bin steps.csv graphs.csv gait.csv; do
    cmp -s "one/$f" "all/$f" || { echo "round $r: $f differs" >&2; exit 1; }
  done
  echo "$r one=$(seconds "$t0" "$t1") shards=$(seconds "$t1" "$t2") merge=$(seconds "$t2" "$t3")" \
    "shards_threads1=$(seconds "$t3" "$t4") load=$(cut -d' ' -f1 /proc/loadavg)"
done
