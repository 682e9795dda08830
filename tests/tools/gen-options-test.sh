#!/usr/bin/env bash
# tools/gen-options.py: the committed option table generates, and a bad row stops the build with
# the row's key and what is wrong (a default outside its range, a key twice, an unknown field,
# a choice default that is no choice, a pair without its partner).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
gen="$here/tools/gen-options.py"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

python3 "$gen" "$here/resources/options/options.json" "$work/OptionRows.h"
grep -q 'STEPGRAPH_OPTION_FIELDS_STEP' "$work/OptionRows.h"
grep -q '"contact.on_speed_mps"' "$work/OptionRows.h"

# Each bad table: its rows, then the text the error must contain.
expect_refused() {
  local rows="$1" message="$2"
  printf '{"schema": "stepgraph.options/1", "options": [%s]}\n' "$rows" >"$work/bad.json"
  if python3 "$gen" "$work/bad.json" "$work/bad.h" 2>"$work/err"; then
    echo "FAIL: accepted $rows" >&2
    exit 1
  fi
  if ! grep -qF "$message" "$work/err"; then
    echo "FAIL: for $rows expected '$message', got: $(cat "$work/err")" >&2
    exit 1
  fi
  if [ -e "$work/bad.h" ]; then
    echo "FAIL: a header was written for a bad table" >&2
    exit 1
  fi
}
row='"group": "synthesis", "scope": "synthesis", "type": "number", "field": "x", "help": "h"'
expect_refused "{\"key\": \"a.b\", $row, \"default\": 5, \"min\": 0, \"max\": 1}" \
  "option a.b: the default 5 is above its range"
expect_refused "{\"key\": \"a.b\", $row, \"default\": 0, \"min\": 0, \"min_open\": true}" \
  "option a.b: the default 0 is below its range"
expect_refused "{\"key\": \"a.b\", $row, \"default\": 1}, {\"key\": \"a.b\", $row, \"default\": 1}" \
  "option a.b: key given twice"
expect_refused "{\"key\": \"a.b\", $row, \"default\": 1, \"deflaut\": 2}" \
  "option a.b: unknown field \"deflaut\""
expect_refused "{\"key\": \"a.c\", \"group\": \"view\", \"scope\": \"view\", \"type\": \"choice\", \"choices\": [\"x\", \"y\"], \"default\": \"z\", \"help\": \"h\"}" \
  "option a.c: the default 'z' is not one of its choices"
expect_refused "{\"key\": \"a.b\", $row, \"default\": 1, \"flag\": \"--ab\", \"pair\": \"a.missing\"}" \
  "option a.b: \"pair\" a.missing is no other option of its type"
expect_refused "{\"key\": \"a.b\", \"group\": \"analysis\", \"scope\": \"step\", \"type\": \"number\", \"default\": 1, \"help\": \"h\"}" \
  "option a.b: a step option names its C++ \"field\""
echo "gen-options: the table generates; 7 bad tables refused with their key"
