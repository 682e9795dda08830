#!/usr/bin/env bash
# Builds the hostile-input corpus in WORK: the reproducers committed in tests/data/hostile, plus
# the ones git cannot or should not hold, generated here: files too big for the repository
# (100,000 nested joints, 2 MB tokens and lines, a 300 MB sparse file), special files (a FIFO,
# a link to /dev/zero, a folder with a symlink cycle), a Latin-1 file name, and, when the shared
# takes are there, a lookup table whose clip lies beyond its real take.
#
#   tests/hostile/make-corpus.sh WORK        (WORK is emptied first)
# Environment: STEPGRAPH_DATA (default ../shared/mocap beside the checkout).
set -euo pipefail
work="${1:?usage: make-corpus.sh WORK}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
data="${STEPGRAPH_DATA:-$root/../shared/mocap}"

rm -rf "$work"
mkdir -p "$work"
cp -R "$root/tests/data/hostile/." "$work/"
mkdir -p "$work/generated" "$work/cycle/a"
g="$work/generated"

# A BVH header with 6 root channels, for files that only need their frame data to be hostile.
header() {
  printf 'HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n'
  printf '  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n}\n'
}

# 100,000 nested joints, 3.4 MB: `inspect` printed 10 GB (indentation by depth) and the BVH
# writer asked for 2.5 GB; beyond the joints and depth limits now.
awk 'BEGIN {
  n = 100000
  print "HIERARCHY"; print "ROOT j0"; print "{"; print "OFFSET 0 0 0"
  print "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation"
  for (i = 1; i < n; i++) { print "JOINT j" i; print "{"; print "OFFSET 0 1 0" }
  for (i = 1; i < n; i++) print "}"
  print "}"; print "MOTION"; print "Frames: 1"; print "Frame Time: 0.01"; print "0 0 0 0 0 0"
}' >"$g/deep-100k-joints.bvh"

# 20,000 joints side by side (beyond the joints limit, within the depth limit).
awk 'BEGIN {
  print "HIERARCHY"; print "ROOT Hips"; print "{"; print "OFFSET 0 0 0"
  print "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation"
  for (i = 1; i <= 20000; i++) { print "JOINT j" i; print "{"; print "OFFSET 0 1 0"; print "}" }
  print "}"; print "MOTION"; print "Frames: 1"; print "Frame Time: 0.01"; print "0 0 0 0 0 0"
}' >"$g/wide-20k-joints.bvh"

# Binary garbage tokens without a blank: 2 MB (beyond the line limit) and 900 KB (within it,
# where the message must still quote only a few hundred bytes).
garbage() { head -c "$1" /dev/urandom | tr -d ' \t\r\n\f\v'; }
{ printf 'HIERARCHY\nROOT '; garbage 2000000; printf '\n'; } >"$g/token-2mb.bvh"
{ printf 'HIERARCHY\n'; garbage 900000; printf '\n'; } >"$g/token-900k.bvh"
# A frame line of 2 MB of numbers.
{ header; printf 'MOTION\nFrames: 1\nFrame Time: 0.01\n'
  awk 'BEGIN { for (i = 0; i < 400000; i++) printf "1.25 "; print "" }'; } >"$g/line-2mb.bvh"
# 300 MB, sparse (no disk used): beyond the file-size limit, refused before reading.
header >"$g/sparse-300mb.bvh"
truncate -s 300M "$g/sparse-300mb.bvh"
# A FIFO (reading it used to hang) and a link to /dev/zero (read until bad_alloc).
mkfifo "$g/fifo.bvh"
ln -s /dev/zero "$g/zero.bvh"
ln -s /dev/zero "$work/tables/zero.bvh"
mkfifo "$work/tables/fifo.bvh"
# Lookup tables that are not files at all.
ln -s /dev/zero "$g/lookup-dev-zero.json"
mkfifo "$g/lookup-fifo.json"
# A Latin-1 file name (analyze used to write nothing), and a manifest row naming it.
printf -v latin1 'caf\xe9.bvh'
cp "$work/bvh/latin1-joint-names.bvh" "$work/manifests/$latin1"
mkdir -p "$g/latin1-folder"
cp "$work/bvh/latin1-joint-names.bvh" "$g/latin1-folder/$latin1"
# A folder whose subfolder links back up (a/up -> ..): one take, analysed 41 times before.
cp "$work/bvh/latin1-joint-names.bvh" "$work/cycle/take.bvh"
ln -s .. "$work/cycle/a/up"
# Manifest rows naming special files.
printf 'file\tactions\n../generated/fifo.bvh\twalk>run\n../generated/zero.bvh\twalk>run\n' \
  >"$work/manifests/special-files.tsv"

# ASF/AMC: 1,200,000 frames without bone lines (frames limit), a chain of 2,000 bones (depth).
cp "$root/tests/data/asfamc/tiny.asf" "$work/asfamc/many-frames.asf"
{ printf ':FULLY-SPECIFIED\n:DEGREES\n'; seq 1 1200000; } >"$work/asfamc/many-frames_01.amc"
awk 'BEGIN {
  print ":version 1.10"; print ":name chain"; print ":units"; print "  length 0.45"; print "  angle deg"
  print ":root"; print "  order TX TY TZ RX RY RZ"; print "  axis XYZ"; print "  position 0 0 0"
  print "  orientation 0 0 0"; print ":bonedata"
  for (i = 1; i <= 2000; i++) {
    print "begin"; print "  name b" i; print "  direction 0 1 0"; print "  length 1"
    print "  axis 0 0 0 XYZ"; print "end"
  }
  print ":hierarchy"; print "begin"; print "  root b1"
  for (i = 1; i < 2000; i++) print "  b" i " b" i + 1
  print "end"
}' >"$work/asfamc/deep-chain.asf"
printf ':FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\n' >"$work/asfamc/deep-chain_01.amc"

# C3D (tests/hostile/make-c3d.py wrote the small ones): a header declaring 1.2 million frames
# of one int16 point, padded to hold them (9.6 MB: a long take, within the limits since they
# admit long captures, EXPECT.tsv); a sparse 300 MB file (within file_bytes now: its declared
# frames read); a sparse 9 GB one (beyond file_bytes, refused before reading); a FIFO and a
# link to /dev/zero. (c3d/c11-long-frames-4e9.c3d is beyond the frames limit.)
cp "$work/c3d/c35-long-frames-1.2e6-header.c3d" "$g/c3d-1.2e6-frames.c3d"
truncate -s 9700000 "$g/c3d-1.2e6-frames.c3d"
cp "$work/c3d/c30-sgi-int16.c3d" "$g/sparse-300mb.c3d"
truncate -s 300M "$g/sparse-300mb.c3d"
cp "$work/c3d/c30-sgi-int16.c3d" "$g/sparse-9g.c3d"
truncate -s 9G "$g/sparse-9g.c3d"
mkfifo "$g/fifo.c3d"
ln -s /dev/zero "$g/zero.c3d"

# JSON nested 100,000 deep (the parsers and destructors must not recurse on it).
awk 'BEGIN { printf "{\"description\": "; for (i = 0; i < 100000; i++) printf "["
  for (i = 0; i < 100000; i++) printf "]"; print "}" }' >"$work/configs/nested-100k.json"

# Issue 25 (files from the wild, faults). JSON of 3 MB in the shapes that were quadratic (1 MB
# took over a minute; every command reads them, ASan included: tests/io/graphs/LargeJsonTest
# reads 10 MB): a million empty objects (config, lookup table), 120,000 takes in one object
# (annotations beside a manifest).
awk 'BEGIN { printf "{\"description\": ["; for (i = 0; i < 1000000; i++) printf (i ? ",{}" : "{}")
  print "]}" }' >"$work/configs/empty-objects-3mb.json"
awk 'BEGIN { printf "{\"schema\": \"stepgraph.lookup/2\", \"graphs\": ["
  for (i = 0; i < 1000000; i++) printf (i ? ",{}" : "{}"); print "]}" }' \
  >"$work/tables/empty-objects-3mb.json"
# The folders of special/ get runs of their own (run-hostile.sh), not every command.
sp="$work/special"
mkdir -p "$sp/annotations-3mb" "$sp/annotations-3mb-key"
printf 'file\tactions\n' >"$sp/annotations-3mb/MANIFEST.tsv"
awk 'BEGIN { printf "{\"schema\": \"stepgraph.annotations/1\", \"takes\": {"
  for (i = 0; i < 120000; i++) printf "%s\"take/%d.bvh\": {\"note\": \"n\"}", (i ? "," : ""), i
  print "}}" }' >"$sp/annotations-3mb/annotations.json"
# A key of 3 MB and labels of 1 MB: echoed whole before (6.6 MB on stderr and stdout).
printf 'file\tactions\n' >"$sp/annotations-3mb-key/MANIFEST.tsv"
{ printf '{"schema": "stepgraph.annotations/1", "takes": {"'; head -c 3000000 /dev/zero | tr '\0' k
  printf '": {"labels": "walk>'; head -c 1000000 /dev/zero | tr '\0' l; printf '"}}}\n'; } \
  >"$sp/annotations-3mb-key/annotations.json"
# A take linked to /proc/self/environ (put the environment into stderr and report.md).
ln -s /proc/self/environ "$g/env.bvh"
ln -s /proc/self/environ "$g/env.c3d"  # the C3D reader reads whole files: refused the same way
# Folders of 200-byte names nested beyond PATH_MAX (4096) with a take at the bottom: folder
# mode skipped it without a word. Made one level at a time (no single path may be that long).
mkdir -p "$sp/long-path"
(cd "$sp/long-path" && name="$(printf 'd%.0s' $(seq 200))" &&
  for _ in $(seq 22); do mkdir "$name" && cd "$name"; done &&
  cp "$work/bvh/latin1-joint-names.bvh" deep.bvh)
# 9,990 joints, 470 frames, within every per-file limit: inspect --contacts took 1 GB.
awk 'BEGIN { n = 9990
  print "HIERARCHY"; print "ROOT Hips"; print "{"; print "OFFSET 0 0 0"
  print "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation"
  for (s = 0; s < 2; s++) { print "JOINT " (s ? "RightFoot" : "LeftFoot"); print "{"
    print "OFFSET " (s ? -10 : 10) " -90 0"; print "CHANNELS 1 Xrotation"
    print "End Site"; print "{"; print "OFFSET 0 -5 10"; print "}"; print "}" }
  for (i = 1; i <= n; i++) { print "JOINT j" i; print "{"; print "OFFSET 0 1 0"
    print "CHANNELS 1 Xrotation"; print "}" }
  print "}"; print "MOTION"; print "Frames: 470"; print "Frame Time: 0.0083333"
  for (f = 0; f < 470; f++) { printf "%d 90 0 0 0 0", f; for (i = 0; i < n + 2; i++) printf " 1.5"
    print "" } }' >"$sp/wide-9990-joints-470-frames.bvh"
# 10,000 rows of one small take: the run's memory grows with the takes (6 GB once, then an
# internal error); with a memory bound the run stops with a clear message.
mkdir -p "$sp/many-takes"
cp "$work/bvh/latin1-joint-names.bvh" "$sp/many-takes/t.bvh"
{ printf 'file\tactions\trepetition\n'; seq 1 10000 | awk '{ print "t.bvh\twalk>run\t" $1 }'; } \
  >"$sp/many-takes/MANIFEST.tsv"
# Frame rows after the declared frames (an assimp model three.js reads; Second Life keyframe
# rows): read as the declared frames and a warning.
{ cat "$work/bvh/b02-fewer-frames-than-lines.bvh"; printf '1 2 3 4 5 6 7 8\n1 2 3 4 5 6 7 8 9 10 11\n'; } \
  >"$g/second-life-keyframe-rows.bvh"

# A real take with a clip far beyond its frames (synthesis indexed past the motion before).
if [ -f "$data/MANIFEST.tsv" ] && [ -f "$data/cmu_bvh/02/02_02.bvh" ]; then
  sed -e "s#\"../bvh/latin1-joint-names.bvh\"#\"$(realpath "$data/cmu_bvh/02/02_02.bvh")\"#" \
    "$work/tables/clip-beyond-its-take.json" >"$work/tables/clip-beyond-real-take.json"
fi
echo "make-corpus: $(find "$work" -type f -o -type p -o -type l | wc -l) files in $work"
