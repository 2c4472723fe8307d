#!/usr/bin/env python3
"""Each scenario key is documented once: in its Visit doc string.

A parameter struct lists its keys in `template <typename A> void Serialize(A* a)` as
`a->Visit("key", &field, "doc")`; that doc string is what `tacsim keys` prints and
docs/scenario-keys.md is generated from. Fails (exit 1, one line per problem,
`file:line: key 'KEY' (field FIELD) ...`) when a field visited in a Serialize body also carries a
`///` doc comment at its declaration (a `///<` after it or `///` lines right above it): the two
would drift. Fields that are not visited (not scenario keys) may keep their `///` comments.
Usage: check_key_docs_once.py SRC_DIR
"""
import pathlib
import re
import sys

SERIALIZE = re.compile(r"template\s*<\s*typename\s+\w+\s*>\s*void\s+Serialize\s*\(\s*\w+\s*\*\s*\w+\s*\)\s*\{")
VISIT = re.compile(r"\bVisit\s*\(\s*\"([^\"]+)\"\s*,\s*&\s*(\w+)")
STRUCT = re.compile(r"\b(?:struct|class)\s+\w+[^;{()]*\{")


def matching_brace(text, open_at):
    """Index of the brace closing the one at open_at (comments and strings are not special: the
    headers scanned keep braces balanced in both)."""
    depth = 0
    for i in range(open_at, len(text)):
        if text[i] == "{":
            depth += 1
        elif text[i] == "}":
            depth -= 1
            if depth == 0:
                return i
    return len(text) - 1


def line_of(text, at):
    return text.count("\n", 0, at) + 1


def problems_in(path, root):
    text = path.read_text(encoding="utf-8", errors="replace")
    lines = text.split("\n")
    structs = []
    for m in STRUCT.finditer(text):
        open_at = m.end() - 1
        structs.append((open_at, matching_brace(text, open_at)))
    for m in SERIALIZE.finditer(text):
        body_open = m.end() - 1
        body_close = matching_brace(text, body_open)
        enclosing = [s for s in structs if s[0] < m.start() and body_close <= s[1]]
        if not enclosing:
            continue
        s_open, s_close = max(enclosing, key=lambda s: s[0])  # the innermost struct
        for key, field in VISIT.findall(text[body_open:body_close]):
            decl = re.compile(r"^[ \t]*[A-Za-z_][^\n;(){}=/]*?[\w>*&]\s+" + re.escape(field) +
                              r"\s*(?:=|\{|;)", re.MULTILINE)
            for d in decl.finditer(text, s_open, s_close):
                if body_open <= d.start() <= body_close:
                    continue
                n = line_of(text, d.start())
                line = lines[n - 1]
                above = n - 2
                has_doc = "///" in line
                while above >= 0 and lines[above].lstrip().startswith("///"):
                    has_doc = True
                    above -= 1
                if has_doc:
                    yield (f"{path.relative_to(root)}:{n}: key '{key}' (field {field}) has a /// "
                           f"comment and a Visit doc: merge the comment into the Visit string "
                           f"and delete it")


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    src = pathlib.Path(sys.argv[1]).resolve()
    root = src.parent
    found = []
    scanned = 0
    for path in sorted(src.rglob("*.h")):
        text = path.read_text(encoding="utf-8", errors="replace")
        if not SERIALIZE.search(text):
            continue
        scanned += 1
        found.extend(problems_in(path, root))
    if scanned == 0:
        print(f"check_key_docs_once: no Serialize bodies under {src}", file=sys.stderr)
        return 2
    for p in found:
        print(p)
    if found:
        print(f"{len(found)} visited field(s) documented twice", file=sys.stderr)
        return 1
    print(f"check_key_docs_once: {scanned} headers with Serialize bodies, every key documented once")
    return 0


if __name__ == "__main__":
    sys.exit(main())
