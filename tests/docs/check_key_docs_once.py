#!/usr/bin/env python3
"""Each scenario key is documented once: in the `doc:` of its field in the section's schema.

A parameter section is declared in a schema (src/FOLDER/NAME.yaml, read by tools/param_gen, which
writes the header with the struct and its Serialize list of `a->Visit("key", &field, "doc")`);
that doc is what `tacsim keys` prints and docs/scenario-keys.md is generated from. Fails (exit 1,
one line per problem, `file:line: key 'KEY' ...`) when a schema's field has no doc (no `doc:` and
no `choices:` table), two `doc:` entries (a YAML reader keeps the last one silently), or a `#`
comment inside its entry beside the doc (the two would drift: merge the comment into the doc; a
comment above a field's `- key:` line is a note on the schema and allowed). A header written by
hand that still has a Serialize body is held to the old rule: a visited field carries no `///`
doc comment at its declaration (a `///<` after it or `///` lines right above it). Fields that are
not visited (not scenario keys) may keep their `///` comments.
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


FIELD = re.compile(r"^(\s*)- key:\s*(\w+)")
STRUCT_NAME = re.compile(r"^\s*- name:\s*(\w+)")


def schema_problems(path, root):
    """The fields of a schema (the subset of YAML tools/param_gen reads) and their docs."""
    lines = path.read_text(encoding="utf-8", errors="replace").split("\n")
    fields = []  # [struct, key, line, dash indent (-1: entry ended), [(line, text, quoted)]]
    struct = "?"
    in_string = False
    for n, line in enumerate(lines, 1):
        if not in_string:
            m = STRUCT_NAME.match(line)
            if m:
                struct = m.group(1)
            m = FIELD.match(line)
            if m:
                fields.append([struct, m.group(2), n, len(m.group(1)), []])
            elif fields and line.strip() and (len(line) - len(line.lstrip())) <= fields[-1][3]:
                fields[-1][3] = -1  # the entry ended (a comment or entry at its dash's indent)
        if fields and fields[-1][3] >= 0:
            fields[-1][4].append((n, line, in_string))
        quotes = line.count('"') - line.count('\\"')  # a double-quoted doc may span lines
        in_string = in_string != (quotes % 2 == 1)
    for struct, key, n, _, entry in fields:
        where = f"{path.relative_to(root)}:{n}: key '{key}' ({struct})"
        docs = [ln for ln, text, quoted in entry if not quoted and re.match(r"^\s*doc:", text)]
        choices = [ln for ln, text, quoted in entry
                   if not quoted and re.match(r"^\s*choices:", text)]
        comments = [ln for ln, text, quoted in entry
                    if not quoted and (text.strip().startswith("#") or
                                       re.search(r"^[^\"]*\s#", text))]
        # a view's field cut `from:` a field above has that field's doc
        froms = [ln for ln, text, quoted in entry if not quoted and re.match(r"^\s*from:", text)]
        if froms and docs:
            yield (f"{where} has a doc beside its from: (line {froms[0]}), which already gives "
                   f"it the doc of its source: delete one")
        if not docs and not choices and not froms:
            yield f"{where} has no doc: give it a doc: (what it is, its unit, what 0 means)"
        if len(docs) > 1:
            yield (f"{where} is documented twice (doc: at lines "
                   f"{', '.join(str(d) for d in docs)}): keep one")
        for c in comments:
            yield (f"{path.relative_to(root)}:{c}: key '{key}' ({struct}) has a # comment beside "
                   f"its doc: merge the comment into the doc and delete it")


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    src = pathlib.Path(sys.argv[1]).resolve()
    root = src.parent
    found = []
    scanned = 0
    schemas = 0
    for path in sorted(src.rglob("*.yaml")):
        text = path.read_text(encoding="utf-8", errors="replace")
        if not re.search(r"^structs:", text, re.MULTILINE):
            continue
        schemas += 1
        found.extend(schema_problems(path, root))
    for path in sorted(src.rglob("*.h")):
        text = path.read_text(encoding="utf-8", errors="replace")
        if not SERIALIZE.search(text):
            continue
        scanned += 1
        found.extend(problems_in(path, root))
    if schemas + scanned == 0:
        print(f"check_key_docs_once: no schemas or Serialize bodies under {src}", file=sys.stderr)
        return 2
    for p in found:
        print(p)
    if found:
        sys.stdout.flush()
        print(f"{len(found)} key doc problem(s)", file=sys.stderr)
        return 1
    print(f"check_key_docs_once: {schemas} schemas and {scanned} hand-written headers with "
          f"Serialize bodies, every key documented once")
    return 0


if __name__ == "__main__":
    sys.exit(main())
