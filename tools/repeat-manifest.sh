#!/usr/bin/env bash
# A corpus N times the size of a manifest's, for scale runs (docs/performance.md, "Scale"):
# every take row repeated N times with the manifest's `repetition` column (repetition r of a
# file is the take FILE@repR), in OUTDIR/MANIFEST.tsv beside a link OUTDIR/data to the
# manifest's folder, so that every path stays below the manifest's folder. Nothing is copied.
#
#   tools/repeat-manifest.sh N MANIFEST OUTDIR
set -euo pipefail
n="${1:?usage: tools/repeat-manifest.sh N MANIFEST OUTDIR}"
manifest="$(realpath "${2:?usage: tools/repeat-manifest.sh N MANIFEST OUTDIR}")"
out="${3:?usage: tools/repeat-manifest.sh N MANIFEST OUTDIR}"
mkdir -p "$out"
ln -sfn "$(dirname "$manifest")" "$out/data"
awk -F '\t' -v OFS='\t' -v n="$n" '
  NR == 1 {
    for (i = 1; i <= NF; ++i) {
      if ($i == "file") fileCol = i
      if ($i == "actions") actionsCol = i
      if ($i == "repetition") repCol = i
    }
    if (!fileCol) { print "no file column" > "/dev/stderr"; exit 1 }
    if (!repCol) { repCol = NF + 1; $repCol = "repetition" }
    print
    next
  }
  {
    $fileCol = "data/" $fileCol
    action = tolower($actionsCol)
    if (action == "skeleton" || action == "doc") { print; next }
    for (r = 1; r <= n; ++r) { $repCol = r; print }
  }' "$manifest" >"$out/MANIFEST.tsv"
echo "$out/MANIFEST.tsv: $(($(wc -l <"$out/MANIFEST.tsv") - 1)) rows"
