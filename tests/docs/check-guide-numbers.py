#!/usr/bin/env python3
"""The numbers docs/user-guide.md quotes about the shared takes are the data's today.

The guide's screenshots are checked against the commands that draw them
(check-doc-screenshots.py); its text quotes counts and a synthesis that went stale as the corpus
grew (issue 23: "14 takes, 10 transitions" while the app showed 88 and 14). This runs
`stepgraph analyze` on the shared manifest and the guide's synthesis example through
`stepgraph synth`, and checks every sentence that quotes them:

  * "MANIFEST.tsv: N takes, M transitions" and "N takes loaded, F failed, M transition graphs
    (K measured)": takes loaded (mirrored copies not counted), graphs (derived ones included),
    measured graphs;
  * "N captures (mirrored copies folded in), aligned on the step of E root velocity; window
    -B..A": run > stop's subtitle;
  * "N walk → run captures" and "run → stop with N captures";
  * "λ = L" and "Synthesised run > stop: S steps, F frames": --synthesize 'run>stop:4.2:0.6'.

  check-guide-numbers.py --stepgraph PATH --data DIR --guide docs/user-guide.md --scratch DIR

Exit 0 when every quoted number matches (and each sentence is found), 1 otherwise, with the
sentence, what it says and what the data give.
"""
import argparse
import json
import os
import re
import subprocess
import sys


def run(argv):
    done = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0:
        sys.exit(f"check-guide-numbers: {' '.join(argv)} failed ({done.returncode}):\n{done.stdout}")
    return done.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stepgraph", required=True)
    parser.add_argument("--data", required=True, help="the shared takes (MANIFEST.tsv)")
    parser.add_argument("--guide", required=True)
    parser.add_argument("--scratch", required=True)
    a = parser.parse_args()
    manifest = os.path.join(a.data, "MANIFEST.tsv")
    if not os.path.isfile(manifest):
        sys.exit(f"check-guide-numbers: no {manifest} (the shared takes are needed)")
    os.makedirs(a.scratch, exist_ok=True)
    out = os.path.join(a.scratch, "analysis")
    summary = run([a.stepgraph, "analyze", manifest, "--out", out])
    loaded = re.search(r"analysed (\d+) takes .*?\((\d+) failed", summary)
    if not loaded:
        sys.exit(f"check-guide-numbers: cannot read analyze's summary:\n{summary}")
    takes, failed = int(loaded.group(1)), int(loaded.group(2))
    with open(os.path.join(out, "lookup.json"), encoding="utf-8") as f:
        table = json.load(f)
    graphs = table["graphs"]
    measured = sum(1 for g in graphs if not g["derived"])

    def graph(origin, target):
        return next(g for g in graphs if g["origin"] == origin and g["target"] == target)

    def captures(g):
        return len({t["capture"] for t in g["takes"]})

    run_stop = graph("run", "stop")
    walk_run = graph("walk", "run")
    report = os.path.join(a.scratch, "run_stop.json")
    run([a.stepgraph, "synth", "--table", out, "--from", "run", "--to", "stop", "--v-from", "4.2",
         "--v-to", "0.6", "--out", os.path.join(a.scratch, "run_stop.bvh"), "--report", report,
         "--quiet"])
    with open(report, encoding="utf-8") as f:
        synthesis = json.load(f)

    with open(a.guide, encoding="utf-8") as f:
        guide = f.read()
    minus = "[-\u2212]"
    checks = [
        (r"MANIFEST\.tsv: (\d+) takes, (\d+) transitions", [takes, len(graphs)]),
        (r"(\d+) takes loaded, (\d+) failed, (\d+) transition graphs \((\d+) measured\)",
         [takes, failed, len(graphs), measured]),
        (r"(\d+) captures \(mirrored copies folded in\), aligned on the step of (\w+) root "
         r"velocity; window " + minus + r"(\d+)\.\.(\d+)",
         [captures(run_stop), "minimum" if run_stop["extreme"] == "min" else "maximum",
          run_stop["steps_before"], run_stop["steps_after"]]),
        (r"(\d+) walk → run captures", [captures(walk_run)]),
        (r"run → stop with (\d+) captures", [captures(run_stop)]),
        (r"run → stop mean \(λ = ([0-9.]+)\)", [f"{synthesis['lambda']:.2f}"]),
        (r"Synthesised run > stop: (\d+) steps, (\d+) frames",
         [len(synthesis["steps"]), synthesis["frames"]]),
    ]
    problems = []
    for pattern, expected in checks:
        # A sentence may wrap anywhere: a space in a pattern matches any run of white space.
        found = list(re.finditer(pattern.replace(" ", r"\s+"), guide))
        if not found:
            problems.append(f"not found in the guide: /{pattern}/ (the data give {expected})")
        for m in found:
            said = [int(g) if g.isdigit() else g for g in m.groups()]
            want = [e if isinstance(e, str) else int(e) for e in expected]
            if said != want:
                line = guide.count("\n", 0, m.start()) + 1
                problems.append(f"{a.guide}:{line}: '{m.group(0)}' but the data give {want}")
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"check-guide-numbers: {len(checks)} quoted facts match the data ({takes} takes, "
          f"{len(graphs)} graphs, {measured} measured)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
