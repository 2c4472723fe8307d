#!/usr/bin/env python3
"""Exit 1 unless every point of a sweep folder's sweep.csv completed all of its runs.

Usage: every_point_completes.py SWEEP_DIR
Prints each point that did not, with its axis values and its outcome counts.
"""
import csv
import sys


def main(sweep_dir):
    with open(f"{sweep_dir}/sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print(f"{sweep_dir}/sweep.csv: no points")
        return 1
    outcome_columns = [c for c in rows[0] if c not in ("point", "runs", "ok", "failure") and
                       not c.endswith(("_mean", "_std", "_pct")) and "." not in c]
    axis_columns = [c for c in rows[0] if "." in c and not c.endswith(("_mean", "_std"))]
    bad = [r for r in rows if int(r["completed"]) != int(r["runs"])]
    for r in bad:
        axes = ", ".join(f"{c} = {r[c]}" for c in axis_columns)
        counts = ", ".join(f"{c} {r[c]}" for c in outcome_columns if r[c] not in ("", "0"))
        failure = f" ({r['failure']})" if r.get("failure") else ""
        print(f"point {r['point']} ({axes}): {counts}{failure}")
    runs = sum(int(r["runs"]) for r in rows)
    print(f"{len(rows) - len(bad)} of {len(rows)} points completed every run ({runs} runs)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
