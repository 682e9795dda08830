#!/usr/bin/env python3
"""Turns resources/options/options.json (every option of stepgraph, once) into C++.

    tools/gen-options.py resources/options/options.json OUT/OptionRows.h

The header holds the rows as a constexpr array (key, group, type, default, range, unit, help,
command-line flag) and, per scope, an X-macro that names each row's C++ field, so that the code
binding a row to its struct is written once for every row (analytics/src/OptionTable.cpp and
AnalysisOptionTable.cpp, SynthesisOptionTable.cpp). The file is checked first: a row that names
an unknown group, scope or type, repeats a key, has a default outside its own range or choices,
or pairs with a row that does not exist stops the build with the row's key and what is wrong.
CMake runs this at build time (analytics/CMakeLists.txt); python3 only, no third-party module.
"""

import json
import math
import sys

GROUPS = {"analysis", "synthesis", "view", "limits"}
# Which struct a row's field is in: StepConfig (step detector), AnalysisOptions, SynthesisOptions,
# SynthesisRequest, Limits (the input limits, analytics/Limits.h); view rows bind to the front
# ends' own variables.
SCOPES = {"step", "analysis", "synthesis", "request", "view", "limits"}
TYPES = {"number", "integer", "boolean", "choice", "text"}
KNOWN = {
    "key", "group", "scope", "type", "field", "default", "unit", "min", "max", "min_open",
    "max_open", "choices", "flag", "pair", "negated", "help",
}


class RowError(Exception):
    pass


def check(rows):
    keys = {}
    for i, row in enumerate(rows):
        where = f"options[{i}]"
        if not isinstance(row, dict):
            raise RowError(f"{where}: expected an object")
        key = row.get("key")
        if not isinstance(key, str) or not key:
            raise RowError(f"{where}: expected a \"key\"")
        where = f"option {key}"
        for name in row:
            if name not in KNOWN:
                raise RowError(f"{where}: unknown field \"{name}\" (known: {', '.join(sorted(KNOWN))})")
        if key in keys:
            raise RowError(f"{where}: key given twice")
        keys[key] = row
        for name, allowed in (("group", GROUPS), ("scope", SCOPES), ("type", TYPES)):
            if row.get(name) not in allowed:
                raise RowError(f"{where}: \"{name}\" must be one of {', '.join(sorted(allowed))}")
        if not isinstance(row.get("help"), str) or not row["help"]:
            raise RowError(f"{where}: expected a one-line \"help\"")
        kind = row["type"]
        if kind == "choice":
            choices = row.get("choices")
            if not isinstance(choices, list) or not choices or not all(
                    isinstance(c, str) and c and "|" not in c for c in choices):
                raise RowError(f"{where}: a choice needs \"choices\", a list of names")
        elif "choices" in row:
            raise RowError(f"{where}: only a choice has \"choices\"")
        if ("min" in row or "max" in row) and kind not in ("number", "integer"):
            raise RowError(f"{where}: only numbers have a range")
        for bound in ("min", "max"):
            if bound in row and (not isinstance(row[bound], (int, float)) or isinstance(
                    row[bound], bool) or not math.isfinite(row[bound])):
                raise RowError(f"{where}: \"{bound}\" must be a finite number")
        if "min" in row and "max" in row and row["min"] > row["max"]:
            raise RowError(f"{where}: min > max")
        if row["scope"] in ("step", "analysis", "synthesis", "request", "limits") and kind != "choice":
            if not isinstance(row.get("field"), str) or not row["field"]:
                raise RowError(f"{where}: a {row['scope']} option names its C++ \"field\"")
        if "default" in row:
            check_default(where, row)
        elif row["scope"] != "view":
            raise RowError(f"{where}: expected a \"default\"")
        flag = row.get("flag")
        if flag is not None and (not isinstance(flag, str) or not flag.startswith("--")):
            raise RowError(f"{where}: \"flag\" must start with --")
        if row.get("negated") and (kind != "boolean" or not flag):
            raise RowError(f"{where}: only a boolean with a flag is \"negated\"")
    for key, row in keys.items():
        pair = row.get("pair")
        if pair is not None:
            other = keys.get(pair)
            if other is None or other["type"] != row["type"] or other is row:
                raise RowError(f"option {key}: \"pair\" {pair} is no other option of its type")
            if not row.get("flag") or other.get("flag"):
                raise RowError(f"option {key}: the first of a pair has the flag, the second none")


def check_default(where, row):
    value, kind = row["default"], row["type"]
    if kind in ("number", "integer"):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise RowError(f"{where}: the default must be a finite number")
        if kind == "integer" and value != int(value):
            raise RowError(f"{where}: the default must be a whole number")
        low, high = row.get("min"), row.get("max")
        if low is not None and (value < low or (row.get("min_open") and value == low)):
            raise RowError(f"{where}: the default {value} is below its range")
        if high is not None and (value > high or (row.get("max_open") and value == high)):
            raise RowError(f"{where}: the default {value} is above its range")
    elif kind == "boolean":
        if not isinstance(value, bool):
            raise RowError(f"{where}: the default must be true or false")
    elif not isinstance(value, str):
        raise RowError(f"{where}: the default must be text")
    elif kind == "choice" and value not in row["choices"]:
        raise RowError(f"{where}: the default '{value}' is not one of its choices")


def text_of(value):
    """The default as the C++ table spells it: shortest round-trip numbers (repr), true/false."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if value == int(value) and abs(value) < 1e15:
            return str(int(value))
        return repr(value)
    return value


def c_string(text):
    return json.dumps(text, ensure_ascii=False)


def c_double(value):
    return repr(float(value))


def generate(rows):
    out = [
        "#pragma once",
        "// Generated by tools/gen-options.py from resources/options/options.json: do not edit.",
        "// The rows, in the file's order, and per scope the X-macro that names each row's field.",
        "",
        "#include <cstddef>",
        "",
        "namespace stepgraph::generated {",
        "",
        "struct OptionRow {",
        "  const char* key;",
        "  const char* group;",
        "  const char* scope;",
        "  const char* type;",
        "  const char* unit;",
        "  const char* help;",
        "  bool hasDefault;",
        "  const char* defaultText;",
        "  bool hasMin, hasMax, minOpen, maxOpen;",
        "  double min, max;",
        "  const char* choices;  // '|'-separated",
        "  const char* flag;",
        "  const char* pair;",
        "  bool negated;",
        "};",
        "",
        "inline constexpr OptionRow kOptionRows[] = {",
    ]
    for row in rows:
        fields = [
            c_string(row["key"]), c_string(row["group"]), c_string(row["scope"]),
            c_string(row["type"]), c_string(row.get("unit", "")), c_string(row["help"]),
            "true" if "default" in row else "false",
            c_string(text_of(row["default"]) if "default" in row else ""),
            "true" if "min" in row else "false", "true" if "max" in row else "false",
            "true" if row.get("min_open") else "false", "true" if row.get("max_open") else "false",
            c_double(row.get("min", 0.0)), c_double(row.get("max", 0.0)),
            c_string("|".join(row.get("choices", []))), c_string(row.get("flag", "")),
            c_string(row.get("pair", "")), "true" if row.get("negated") else "false",
        ]
        out.append("    {" + ", ".join(fields) + "},")
    out += [
        "};",
        "inline constexpr std::size_t kOptionRowCount = sizeof kOptionRows / sizeof kOptionRows[0];",
        "",
        "}  // namespace stepgraph::generated",
        "",
    ]
    for scope in sorted(SCOPES - {"view"}):
        bound = [r for r in rows if r["scope"] == scope and "field" in r]
        out.append(f"// X(key, field) for every {scope} row that names a field.")
        out.append(f"#define STEPGRAPH_OPTION_FIELDS_{scope.upper()}(X) \\")
        for r in bound:
            out.append(f"  X({c_string(r['key'])}, {r['field']}) \\")
        out.append("  /* end */")
        out.append("")
    return "\n".join(out)


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: gen-options.py options.json OptionRows.h\n")
        return 2
    source, target = argv[1], argv[2]
    try:
        with open(source, encoding="utf-8") as f:
            document = json.load(f)
        if not isinstance(document, dict) or document.get("schema") != "stepgraph.options/1":
            raise RowError("expected {\"schema\": \"stepgraph.options/1\", \"options\": [...]}")
        rows = document.get("options")
        if not isinstance(rows, list):
            raise RowError("expected \"options\": [...]")
        check(rows)
    except (OSError, ValueError, RowError) as e:
        sys.stderr.write(f"{source}: {e}\n")
        return 1
    text = generate(rows)
    try:
        with open(target, encoding="utf-8") as f:
            if f.read() == text:
                return 0  # unchanged: keep the timestamp, nothing rebuilds
    except OSError:
        pass
    with open(target + ".tmp", "w", encoding="utf-8") as f:
        f.write(text)
    import os
    os.replace(target + ".tmp", target)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
