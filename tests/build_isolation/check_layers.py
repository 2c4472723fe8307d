#!/usr/bin/env python3
"""Checks the include graph of src/ against the layer table: a folder may include headers of its
own layer and of lower ones, never of a higher one. A parameter schema's `includes:` list (the
headers its generated header includes, tools/param_gen) counts as that folder's includes.

usage: check_layers.py [SRC]   (default: src/ of the repository)
Prints every back-arrow as FILE:LINE and exits 1 when there is one, or when a folder of SRC is
not in the table (a new folder must be given a layer here first).
"""
import os
import re
import sys

# lowest first; the folders of one row are one layer and may include each other
LAYERS = [
    ["core"],
    ["estimator", "control"],
    ["onboard"],  # the flight stack
    ["sensors", "faults", "metrics", "rosbag"],  # rosbag: reading rosbag2 bags
    ["scenario"],  # YAML, validation
    ["sim"],  # MuJoCo
    ["render"],
    ["campaign"],
    ["app"],
]
LAYER_OF = {folder: level for level, row in enumerate(LAYERS) for folder in row}
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"/]+)/')
SCHEMA_INCLUDES = re.compile(r"^includes:\s*(\[.*\])?\s*$")


def included(path):
    """(line number, folder, text) of each include of a source file or parameter schema."""
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().split("\n")
    if not path.endswith(".yaml"):
        for number, line in enumerate(lines, 1):
            m = INCLUDE.match(line)
            if m:
                yield number, m.group(1), line.strip()
        return
    for number, line in enumerate(lines, 1):
        m = SCHEMA_INCLUDES.match(line)
        if not m:
            continue
        entries = [(number, e) for e in m.group(1)[1:-1].split(",")] if m.group(1) else []
        for n in range(number, len(lines)):  # a block list: "  - folder/name.h" lines
            item = re.match(r"^\s+-\s+(\S+)", lines[n])
            if not item:
                break
            entries.append((n + 1, item.group(1)))
        for n, entry in entries:
            if "/" in entry:
                yield n, entry.strip().split("/")[0], f"includes: {entry.strip()}"


def describe(level):
    return " / ".join(LAYERS[level])


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    src = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "src")
    folders = sorted(d for d in os.listdir(src) if os.path.isdir(os.path.join(src, d)))
    problems = []
    for folder in folders:
        if folder not in LAYER_OF:
            problems.append(f"{os.path.join(src, folder)}: error: folder has no layer in "
                            "tests/build_isolation/check_layers.py")
            continue
        for dirpath, _, files in sorted(os.walk(os.path.join(src, folder))):
            for name in sorted(files):
                path = os.path.join(dirpath, name)
                for number, target, line in included(path):
                    if target not in LAYER_OF:
                        continue  # a system or third-party header
                    if LAYER_OF[target] > LAYER_OF[folder]:
                        problems.append(
                            f"{path}:{number}: error: {folder} (layer {LAYER_OF[folder]}: "
                            f"{describe(LAYER_OF[folder])}) includes {target}/ (layer "
                            f"{LAYER_OF[target]}: {describe(LAYER_OF[target])}), a higher "
                            f"layer: {line}")
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} include(s) against the layer table (lowest first): " +
              "; ".join(describe(level) for level in range(len(LAYERS))))
        return 1
    print(f"{len(folders)} folders of {src} follow the layer table")
    return 0


if __name__ == "__main__":
    sys.exit(main())
