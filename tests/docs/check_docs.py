#!/usr/bin/env python3
"""The documentation stays usable and self-contained.

Fails (exit 1, one line per problem naming the file and line) when
  - README.md is longer than 250 lines,
  - a file in src/, tests/, docs/, scripts/ or the README refers to a document outside the
    repository (a path into the seed folder beside a checkout, or its documents by name) or to an issue
    number that no user has a tracker for,
  - a relative link in README.md or docs/**/*.md points to a file that does not exist.
Usage: check_docs.py REPO_ROOT
"""
import pathlib
import re
import sys

README_MAX_LINES = 250
# The names are assembled from parts so that this file, which must name them, does not itself
# read as a reference to them: the seed folder beside a checkout and its documents.
_SEED = "sha" + "red"
_SEED_DOCS = ["sys" + "tem-spec", "style" + "-anchors", "mujoco-2\\.2\\.2" + "-notes"]
OUTSIDE = re.compile(
    r"\.\./" + _SEED + r"|(?<![\w.-])" + _SEED + r"/|\b[Ii]ssues? #?[0-9]|" +
    "|".join(_SEED_DOCS) + r"|(?<![\w/-])des" + r"ign\.md|(?<![\w/-])pa" + r"per\.md")
LINK = re.compile(r"\]\(([^)\s]+)\)")
SCANNED = ("src", "tests", "docs", "scripts", "bench", "fuzz", "cmake", "models", "scenarios")
SUFFIXES = {".cc", ".h", ".md", ".txt", ".cmake", ".py", ".sh", ".yaml", ".xml", ".in", ""}


def scanned_files(root):
    yield root / "README.md"
    yield root / "CMakeLists.txt"
    for folder in SCANNED:
        for path in sorted((root / folder).rglob("*")):
            if path.is_file() and path.suffix in SUFFIXES and "data" not in path.parts:
                yield path


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    problems = []
    readme = (root / "README.md").read_text().splitlines()
    if len(readme) > README_MAX_LINES:
        problems.append(f"README.md: {len(readme)} lines, more than {README_MAX_LINES}")
    for path in scanned_files(root):
        try:
            lines = path.read_text().splitlines()
        except UnicodeDecodeError:
            continue
        for number, line in enumerate(lines, 1):
            match = OUTSIDE.search(line)
            if match:
                problems.append(f"{path.relative_to(root)}:{number}: refers outside the "
                                f"repository ('{match.group(0)}'): state the fact here instead")
    pages = [root / "README.md"] + sorted((root / "docs").rglob("*.md"))
    for page in pages:
        in_code = False
        for number, line in enumerate(page.read_text().splitlines(), 1):
            if line.startswith("```"):
                in_code = not in_code
            if in_code:
                continue
            for target in LINK.findall(line):
                if re.match(r"^[a-z]+:", target) or target.startswith("#"):
                    continue
                file_part = target.split("#", 1)[0]
                if not (page.parent / file_part).exists():
                    problems.append(f"{page.relative_to(root)}:{number}: link to '{target}' "
                                    "does not resolve")
    for problem in problems:
        print(problem)
    print(f"check_docs: {len(pages)} pages, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
