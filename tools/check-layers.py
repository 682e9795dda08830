#!/usr/bin/env python3
"""Checks that the layers depend one way (docs/architecture.md): each layer's sources include
only what the layers below it offer, and the renderer reaches the command line's conventions
through the front-end library, never through cli/.

    tools/check-layers.py [SOURCE_DIR]

Prints each include that crosses a layer the wrong way (file, line, what) and exits 1 if any;
the test layers.includes runs it.
"""
import os
import re
import sys

root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))

# Per layer: the folders it lives in, and the include prefixes it may not use.
QT = r"<Q[A-Za-z]+>|<QtCore|<QtWidgets|<QtGui"
VTK = r"<vtk[A-Za-z0-9_]+\.h>"
LAYERS = {
    "analytics": (["analytics"], [r"stepgraph/(io|pipeline|frontend|views|render|studio)/", VTK, QT,
                                  r"<nlohmann/", r"<CLI/"]),
    "io": (["io"], [r"stepgraph/(pipeline|frontend|views|render|studio)/", VTK, QT, r"<CLI/"]),
    "pipeline": (["pipeline"], [r"stepgraph/(frontend|views|render|studio)/", VTK, QT, r"<CLI/"]),
    "frontend": (["frontend"], [r"stepgraph/(views|render|studio)/", VTK, QT]),
    "cli": (["cli"], [r"stepgraph/(views|render|studio)/", VTK, QT]),
    "views": (["gui/views"], [r"stepgraph/(frontend|render|studio)/", QT, r"<CLI/"]),
    "render": (["gui/render"], [r"stepgraph/studio/", QT]),
    # The studio parses its command line as the front ends do (frontend/TableOptions.h: the
    # option table's view rows), but never reaches into the renderer.
    "studio": (["gui/studio"], [r"stepgraph/render/"]),
}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"][^>"]+[>"])')

def generated_by(folder):
    """The text of a layer folder's CMakeLists.txt, where its generated headers are named."""
    path = os.path.join(root, folder, "CMakeLists.txt")
    if not os.path.exists(path):
        return ""
    with open(path, encoding="utf-8") as f:
        return "\n".join(l for l in f if "OUTPUT" in l or ".h" in l)


problems = []
for layer, (folders, forbidden) in LAYERS.items():
    patterns = [re.compile(p) for p in forbidden]
    for folder in folders:
        for dirpath, _, files in os.walk(os.path.join(root, folder)):
            for name in sorted(files):
                if not name.endswith((".h", ".cpp", ".hpp")):
                    continue
                path = os.path.join(dirpath, name)
                with open(path, encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = m.group(1)
                        rel = os.path.relpath(path, root)
                        for p in patterns:
                            if p.search(target):
                                problems.append(f"{rel}:{number}: {layer} includes {target}")
                        # A quoted include without a layer prefix is a neighbour: it must sit in
                        # the same folder (or the layer's own src/include), not in another
                        # layer's folder reached through an include path.
                        if target.startswith('"') and "/" not in target:
                            here = os.path.join(dirpath, target.strip('"'))
                            if not os.path.exists(here):
                                found = any(
                                    os.path.exists(os.path.join(root, fo, sub, target.strip('"')))
                                    for fo in folders for sub in ("src", "include", "")
                                )
                                # A header the layer's own build generates (OptionRows.h,
                                # from resources/options/options.json) is its own too.
                                found = found or any(
                                    target.strip('"') in generated_by(fo) for fo in folders)
                                if not found:
                                    problems.append(f"{rel}:{number}: {layer} includes {target}, "
                                                    "which is not in its own folder")

# The renderer's build must not put cli/ on its include path (it did, for FrontEnd.h).
for cmake in ("gui/render/CMakeLists.txt", "gui/views/CMakeLists.txt", "gui/studio/CMakeLists.txt"):
    path = os.path.join(root, cmake)
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                if re.search(r"\$\{CMAKE_SOURCE_DIR\}/cli\b", line):
                    problems.append(f"{cmake}:{number}: puts cli/ on a GUI target's include path")

for p in problems:
    print(p)
if problems:
    print(f"check-layers: {len(problems)} include(s) cross the layers the wrong way "
          "(docs/architecture.md)")
    sys.exit(1)
print("check-layers: every include follows the layers")
