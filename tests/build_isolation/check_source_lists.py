#!/usr/bin/env python3
"""Every library of src/ lists its sources by name: each .cc file of a folder, and each parameter
schema (.yaml, cmake/TacsimParams.cmake), is named in that folder's CMakeLists.txt, and no
CMakeLists.txt under src/ (nor a function it calls from cmake/) collects sources with
file(GLOB ...). A file dropped into a folder then fails here instead of
being compiled, or not, by accident.

usage: check_source_lists.py SRC_DIR [CMAKE_DIR]
"""
import os
import re
import sys


def problems(src, cmake_dir=None):
    found = []
    for folder, _, files in sorted(os.walk(src)):
        lists = os.path.join(folder, "CMakeLists.txt")
        sources = sorted(f for f in files if f.endswith((".cc", ".yaml")))
        if not sources and not os.path.exists(lists):
            continue
        text = open(lists).read() if os.path.exists(lists) else ""
        if re.search(r"file\s*\(\s*GLOB", text, re.IGNORECASE):
            found.append(f"{lists}: collects files with file(GLOB ...); list the sources by name")
        words = set(re.findall(r"[\w.+-]+\.(?:cc|yaml)\b", text))
        for source in sources:
            if source not in words:
                found.append(f"{os.path.join(folder, source)}: not named in {lists}")
    if cmake_dir:
        for name in sorted(os.listdir(cmake_dir)):
            path = os.path.join(cmake_dir, name)
            if not name.endswith(".cmake"):
                continue
            if re.search(r"GLOB[^\n]*\*\.(?:cc|yaml)", open(path).read()):
                found.append(f"{path}: collects *.cc or *.yaml with a GLOB")
    return found


def main(argv):
    if len(argv) not in (2, 3):
        sys.stderr.write(__doc__)
        return 2
    found = problems(argv[1], argv[2] if len(argv) == 3 else None)
    for line in found:
        print(line)
    if not found:
        print(f"every source under {argv[1]} is listed by name")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
