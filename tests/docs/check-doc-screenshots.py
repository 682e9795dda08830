#!/usr/bin/env python3
"""Every studio screenshot in the docs is what its documented command draws today.

For each ```sh block of a Markdown file that runs `stepgraph-studio ... --screenshot
docs/images/NAME.png`, runs that very command (the build's studio, the shared takes, the image
written to a scratch folder) and compares the result with the committed docs/images/NAME.png
through stepgraph_render_check --compare (the render tests' metric and threshold).

  check-doc-screenshots.py --docs DOC.md... --studio PATH --compare PATH --data DIR
                           [--c3d DIR] --source DIR --scratch DIR [--threshold T] [--update]

../shared/mocap in a command stands for --data, ../shared/c3d for --c3d (default: the c3d
folder beside --data, as the tests find the lab captures).

--update writes the images into docs/images instead (how docs/images are regenerated; look at
each before committing). Exit 0 when every image matches, 1 otherwise, 2 on a usage error.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys


def documented_commands(markdown):
    """(image, argv) for each studio screenshot command in the sh blocks of `markdown`."""
    for block in re.findall(r"```sh\n(.*?)```", markdown, re.S):
        text = block.replace("\\\n", " ")
        for line in text.splitlines():
            if "stepgraph-studio" not in line or "--screenshot docs/images/" not in line:
                continue
            argv = shlex.split(line)
            start = next(i for i, a in enumerate(argv) if a.endswith("stepgraph-studio"))
            argv = argv[start:]
            image = argv[argv.index("--screenshot") + 1]
            yield image, argv


def resolve(arg, image, target, a):
    """One argument of a documented command as the check runs it: the image goes to `target`,
    the shared takes to --data, and a file the docs ship (docs/..., e.g. an annotations file)
    is read from --source, whatever the test's working folder."""
    if arg == image:
        return target
    if arg.startswith("docs/"):
        return os.path.join(a.source, arg)
    return arg.replace("../shared/mocap", a.data).replace("../shared/c3d", a.c3d)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--docs", nargs="+", required=True)
    p.add_argument("--studio", required=True)
    p.add_argument("--compare", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--c3d")
    p.add_argument("--source", required=True)
    p.add_argument("--scratch", required=True)
    p.add_argument("--threshold", default="2")
    p.add_argument("--update", action="store_true")
    a = p.parse_args()
    if not os.path.isfile(os.path.join(a.data, "MANIFEST.tsv")):
        print(f"check-doc-screenshots: no {a.data}/MANIFEST.tsv: the shared takes are needed",
              file=sys.stderr)
        return 1
    if a.c3d is None:
        a.c3d = os.path.join(os.path.dirname(os.path.abspath(a.data)), "c3d")
    os.makedirs(a.scratch, exist_ok=True)
    failures, checked = [], 0
    for doc in a.docs:
        with open(doc, encoding="utf-8") as f:
            commands = list(documented_commands(f.read()))
        for image, argv in commands:
            committed = os.path.join(a.source, image)
            target = committed if a.update else os.path.join(a.scratch, os.path.basename(image))
            run = [a.studio] + [resolve(x, image, target, a) for x in argv[1:]]
            result = subprocess.run(run, capture_output=True, text=True, timeout=120)
            checked += 1
            if result.returncode != 0:
                failures.append(f"{doc}: {image}: the documented command failed "
                                f"({result.returncode}): {result.stderr.strip()}")
                continue
            if a.update:
                print(f"wrote {committed}")
                continue
            compare = subprocess.run(
                [a.compare, "--compare", target, "--baseline", committed, "--threshold",
                 a.threshold], capture_output=True, text=True)
            if compare.returncode != 0:
                failures.append(f"{doc}: {image} no longer matches its command "
                                f"({compare.stdout.strip()} {compare.stderr.strip()}); "
                                f"regenerate with {sys.argv[0]} ... --update")
            else:
                print(f"ok {image}")
    if checked == 0:
        print("check-doc-screenshots: no documented screenshot command found", file=sys.stderr)
        return 1
    for f in failures:
        print(f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
