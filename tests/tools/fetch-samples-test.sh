#!/usr/bin/env bash
# tools/fetch-samples.py against local file:// mirrors (these machines have no internet):
# a constructed list (every file verified and listed; a corrupted, a missing and an oversized
# download each refused by name while the others are kept; a damaged cached copy re-fetched;
# a bad list line named), then the committed list against a mirror in the publisher's layout
# made from ../shared/mocap/cmu_asfamc, whose manifest `stepgraph analyze` reads.
#   tests/tools/fetch-samples-test.sh [STEPGRAPH]
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
fetch="$root/tools/fetch-samples.py"
cli="${1:-}"
data="${STEPGRAPH_DATA:-$root/../shared/mocap}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
expect_rc() { # expect_rc WANT GOT WHAT
  [ "$1" -eq "$2" ] || fail "$3: exit $2, expected $1"
}
manifest_rows() { tail -n +2 "$1/MANIFEST.tsv" | wc -l; }

# ---- A constructed list -------------------------------------------------------------------
mkdir -p "$work/mirror/01" "$work/mirror/02"
printf 'first take\n' >"$work/mirror/01/01_01.amc"
printf 'second take\n' >"$work/mirror/01/01_02.amc"
printf 'a skeleton\n' >"$work/mirror/02/02.asf"
list="$work/list.tsv"
{
  echo "# constructed"
  printf 'file\turl_path\tsha256\tbytes\tsubject\tactions\tframe_time_s\tframes\tdescription\n'
  for f in 01/01_01.amc 01/01_02.amc 02/02.asf; do
    printf 'cmu/%s\t%s\t%s\t%s\ts\twalk\t0.0083333\t1\td\n' "$f" "$f" \
      "$(sha256sum "$work/mirror/$f" | cut -d' ' -f1)" "$(stat -c %s "$work/mirror/$f")"
  done
} >"$list"

out=$("$fetch" "$work/c1" --mirror "file://$work/mirror/" --list "$list" 2>&1)
expect_rc 0 $? "constructed fetch ($out)"
[ "$(manifest_rows "$work/c1")" -eq 3 ] || fail "the manifest lists $(manifest_rows "$work/c1") rows, not 3"
cmp -s "$work/mirror/01/01_02.amc" "$work/c1/cmu/01/01_02.amc" || fail "01_02.amc differs from the mirror"
head -n 1 "$work/c1/MANIFEST.tsv" | grep -q $'^file\t' || fail "the manifest has no file column first"

# Through ./dev, from another folder: a relative DIR is the caller's.
out=$(cd "$work" && "$root/dev" fetch-samples c6 --mirror "$work/mirror" --list "$list" 2>&1)
expect_rc 0 $? "./dev fetch-samples ($out)"
[ -f "$work/c6/MANIFEST.tsv" ] || fail "./dev fetch-samples c6 did not write $work/c6/MANIFEST.tsv"

# Corrupted, then missing, then oversized: each refused by name, the others kept.
printf 'SECOND TAKE\n' >"$work/mirror/01/01_02.amc"  # same size, other bytes
out=$("$fetch" "$work/c2" --mirror "$work/mirror" --list "$list" 2>&1)
expect_rc 1 $? "corrupted download"
grep -q "c2/cmu/01/01_02.amc: refused: SHA-256" <<<"$out" || fail "the corrupted file is not named: $out"
[ ! -e "$work/c2/cmu/01/01_02.amc" ] || fail "a refused download was kept"
[ "$(manifest_rows "$work/c2")" -eq 2 ] || fail "the manifest should list the 2 verified files"
grep -q "01_02" "$work/c2/MANIFEST.tsv" && fail "the manifest lists the refused file"
[ -z "$(find "$work/c2" -name '.fetch-*')" ] || fail "a temporary file was left behind"
rm "$work/mirror/01/01_02.amc"
out=$("$fetch" "$work/c3" --mirror "$work/mirror" --list "$list" 2>&1)
expect_rc 1 $? "missing download"
grep -q "01_02.amc: refused: cannot download" <<<"$out" || fail "the missing file is not named: $out"
[ -e "$work/c3/cmu/02/02.asf" ] || fail "one missing file lost the others"
head -c 100000 /dev/zero >"$work/mirror/01/01_02.amc"
out=$("$fetch" "$work/c4" --mirror "$work/mirror" --list "$list" 2>&1)
expect_rc 1 $? "oversized download"
grep -q "refused: more than the 12 bytes" <<<"$out" || fail "the oversized file is not refused: $out"

# A damaged cached copy is re-hashed and fetched again; a good one is not downloaded.
printf 'second take\n' >"$work/mirror/01/01_02.amc"
printf 'damaged\n' >"$work/c1/cmu/01/01_01.amc"
out=$("$fetch" "$work/c1" --mirror "$work/mirror" --list "$list" 2>&1)
expect_rc 0 $? "re-fetch ($out)"
grep -q "(1 downloaded, 2 already cached)" <<<"$out" || fail "not re-fetched as expected: $out"
cmp -s "$work/mirror/01/01_01.amc" "$work/c1/cmu/01/01_01.amc" || fail "the damaged copy stayed"

# A bad list: the file and line are named, exit 2, nothing fetched.
awk -F'\t' -v OFS='\t' 'NR == 4 { $3 = "not-a-hash" } 1' "$list" >"$work/bad.tsv"
out=$("$fetch" "$work/c5" --mirror "$work/mirror" --list "$work/bad.tsv" 2>&1)
expect_rc 2 $? "bad list"
grep -q "bad.tsv:4: sha256: expected 64 hexadecimal digits" <<<"$out" || fail "the bad line is not named: $out"
printf 'file\tactions\n' >"$work/wrong-columns.tsv"
out=$("$fetch" "$work/c5" --list "$work/wrong-columns.tsv" 2>&1)
expect_rc 2 $? "wrong columns"
grep -q "wrong-columns.tsv:1: expected the columns file, url_path" <<<"$out" || fail "wrong columns: $out"

# ---- The committed list against the shared takes -------------------------------------------
if [ -d "$data/cmu_asfamc" ]; then
  # The publisher's layout: subjects/SS/FILE.
  for d in "$data"/cmu_asfamc/*/; do
    s="$(basename "$d")"
    mkdir -p "$work/publisher/subjects/$s"
    cp "$d"* "$work/publisher/subjects/$s/"
  done
  out=$("$fetch" "$work/cmu" --mirror "file://$work/publisher/subjects/" 2>&1)
  expect_rc 0 $? "the committed list against the shared takes ($out)"
  want=$(grep -vc '^#' "$root/resources/samples/cmu-asfamc.tsv")
  [ "$(manifest_rows "$work/cmu")" -eq $((want - 1)) ] || fail "not every listed file was verified"
  if [ -n "$cli" ]; then
    out=$("$cli" analyze "$work/cmu/MANIFEST.tsv" --out "$work/cmu-out" 2>&1)
    expect_rc 0 $? "stepgraph analyze of the fetched manifest ($out)"
    grep -q "analysed 46 takes" <<<"$out" || fail "the fetched manifest did not analyse its 46 takes: $out"
  fi
elif [ "${STEPGRAPH_REQUIRE_DATA:-0}" = 1 ]; then
  fail "STEPGRAPH_REQUIRE_DATA=1 but $data/cmu_asfamc is missing"
else
  echo "fetch-samples-test: $data/cmu_asfamc missing: the committed list was not checked"
fi

[ "$failures" -eq 0 ] && echo "fetch-samples-test: all checks passed"
exit $((failures > 0))
