#!/usr/bin/env python3
"""Checks that a batch reproduces the "Measured Table II" a document states.

Usage: check_documented_table.py DOC.md SUMMARY.json [README.md]

DOC.md holds rows `| setN | N | yaw mean | min | max | std | coverage % | ...` (and `| total |`)
after the line starting with "**Measured Table II**". Every documented number must match the
batch within the table's rounding (0.01 deg, 0.1 point) plus a small margin, so a documented
figure cannot drift from the code. README.md, when given, must state the same per-set coverage
in its sentence "mean coverage A / B / C / D / E % for sets 1-5 ... total F %". Exit 1 names each
number that differs.
"""
import json
import re
import sys

YAW_TOLERANCE_DEG = 0.015  # printed to 0.01 deg
COVERAGE_TOLERANCE = 0.15  # printed to 0.1 point
ROW = re.compile(r"^\| (set[1-5]|total) \| (\d+) \|(.*)$")


def documented_rows(path):
    rows = {}
    in_table = False
    with open(path, encoding="utf-8") as f:
        for line_number, line in enumerate(f, start=1):
            if line.startswith("**Measured Table II**"):
                in_table = True
                continue
            if not in_table:
                continue
            match = ROW.match(line.strip())
            if match:
                cells = [c.strip() for c in match.group(3).split("|")]
                rows[match.group(1)] = (line_number, int(match.group(2)),
                                        [float(c) for c in cells[:5]])
            elif rows and not line.startswith("|"):
                break
    return rows


README_COVERAGE = re.compile(r"mean coverage ([\d.]+) / ([\d.]+) / ([\d.]+) / ([\d.]+) / ([\d.]+) %"
                             r"\s+for\s+sets 1-5.*?total ([\d.]+) %", re.S)


def readme_problems(readme_path, rows):
    with open(readme_path, encoding="utf-8") as f:
        match = README_COVERAGE.search(f.read())
    if match is None:
        return [f"{readme_path}: no sentence 'mean coverage A / B / C / D / E % for sets 1-5'"]
    names = ["set1", "set2", "set3", "set4", "set5", "total"]
    return [f"{readme_path}: {name} coverage {stated} %, docs say {rows[name][2][4]}"
            for name, stated in zip(names, match.groups())
            if abs(float(stated) - rows[name][2][4]) > 1e-9]


def main(doc_path, summary_path, readme_path=None):
    rows = documented_rows(doc_path)
    if sorted(rows) != ["set1", "set2", "set3", "set4", "set5", "total"]:
        print(f"{doc_path}: the Measured Table II rows are {sorted(rows)}, want set1-5 and total")
        return 1
    with open(summary_path, encoding="utf-8") as f:
        summary = json.load(f)
    entries = {s.get("paper_set"): s for s in summary["scenarios"]}
    entries["total"] = summary["total"]
    problems = []
    for name, (line_number, n, values) in sorted(rows.items()):
        entry = entries.get(name)
        where = f"{doc_path}:{line_number}: {name}"
        if entry is None:
            problems.append(f"{where}: not in the batch")
            continue
        if entry["n"] != n:
            problems.append(f"{where}: N {entry['n']} scored runs, documented {n}")
        yaw = entry["yaw_error_deg"]
        for stat, documented in zip(["mean", "min", "max", "std"], values[:4]):
            if abs(yaw[stat] - documented) > YAW_TOLERANCE_DEG:
                problems.append(f"{where}: yaw error {stat} {yaw[stat]:.3f} deg, documented "
                                f"{documented}")
        coverage = entry["coverage_pct_mean"]
        if abs(coverage - values[4]) > COVERAGE_TOLERANCE:
            problems.append(f"{where}: coverage {coverage:.2f} %, documented {values[4]}")
    if readme_path is not None:
        problems += readme_problems(readme_path, rows)
    if problems:
        print("the batch does not reproduce the documented Table II:\n  " + "\n  ".join(problems))
        return 1
    print(f"{doc_path}: the documented Table II (6 rows, yaw +-{YAW_TOLERANCE_DEG} deg, coverage "
          f"+-{COVERAGE_TOLERANCE} point) matches {summary_path}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        print(__doc__)
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
