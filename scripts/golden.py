#!/usr/bin/env python3
"""Golden change indication (in the style of PX4 EKF2's replay tests).

A golden case is a scenario whose metrics.json numbers and a down-sampled log.csv (one row per
second, the columns below) are stored under tests/golden/<case>/. `compare` fails on any value
that moved beyond the tolerance and lists what moved; `update` rewrites the stored files from a
run folder, for review in the diff (scripts/update-golden does that for every case).

usage: golden.py compare RUN_DIR GOLDEN_DIR
       golden.py update  RUN_DIR GOLDEN_DIR
"""
import csv
import json
import math
import os
import sys

# metrics.json keys that depend on the machine, not on the simulation
VOLATILE_KEYS = {"wall_time_s", "realtime_factor"}
LOG_COLUMNS = [
    "t_s", "mission_state",
    "true_p_WB_x", "true_p_WB_y", "true_p_WB_z", "true_p_WO_x", "true_p_WO_y", "true_p_WO_z",
    "true_d_m", "true_theta_rad", "normal_force_x19_n",
    "joint_d_m", "joint_theta_rad", "phi_imu_rad",
    "est_valid", "est_p_SO_x", "est_p_SO_z", "est_gamma_SB_rad",
    "des_p_WB_x", "des_p_WB_y", "des_p_WB_z", "des_yaw_rad", "pid_offset_m",
]
EXACT_COLUMNS = {"mission_state", "est_valid"}
ROWS_PER_SAMPLE = 20  # log rows are 20 Hz: one golden row per second
# Values may differ in the last bits between machines (libm variants); a behaviour change moves
# them by far more. Absolute in the value's unit (m, rad, N, %, deg, s) plus relative.
ABS_TOL = 1e-3
REL_TOL = 1e-3


def flatten(value, prefix=""):
    """metrics.json as {"a.b.c": number or string}, volatile keys dropped."""
    out = {}
    if isinstance(value, dict):
        for key, item in value.items():
            if key in VOLATILE_KEYS:
                continue
            out.update(flatten(item, f"{prefix}{key}."))
        return out
    if isinstance(value, list):
        for i, item in enumerate(value):
            out.update(flatten(item, f"{prefix}{i}."))
        return out
    out[prefix.rstrip(".")] = value
    return out


def sampled_log(run_dir):
    with open(os.path.join(run_dir, "log.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    missing = [c for c in LOG_COLUMNS if rows and c not in rows[0]]
    if missing:
        raise SystemExit(f"golden: {run_dir}/log.csv lacks columns {missing}")
    return [{c: row[c] for c in LOG_COLUMNS} for row in rows[::ROWS_PER_SAMPLE]]


def close(a, b):
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str):
        return a == b
    if a is None or b is None:
        return a is b
    if math.isnan(a) and math.isnan(b):
        return True
    return abs(a - b) <= ABS_TOL + REL_TOL * max(abs(a), abs(b))


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return text


def compare(run_dir, golden_dir):
    problems = []
    with open(os.path.join(run_dir, "metrics.json")) as f:
        now = flatten(json.load(f))
    with open(os.path.join(golden_dir, "metrics.json")) as f:
        then = flatten(json.load(f))
    for key in sorted(set(now) | set(then)):
        if key not in now:
            problems.append(f"metrics.json: {key} is gone (golden {then[key]})")
        elif key not in then:
            problems.append(f"metrics.json: {key} is new ({now[key]})")
        elif not close(now[key], then[key]):
            problems.append(f"metrics.json: {key} = {now[key]}, golden {then[key]}")
    log_now = sampled_log(run_dir)
    with open(os.path.join(golden_dir, "log_sampled.csv"), newline="") as f:
        log_then = list(csv.DictReader(f))
    if len(log_now) != len(log_then):
        problems.append(f"log: {len(log_now)} sampled rows, golden {len(log_then)}")
    for i, (a, b) in enumerate(zip(log_now, log_then)):
        for column in LOG_COLUMNS:
            x, y = as_number(a[column]), as_number(b.get(column, ""))
            same = x == y if column in EXACT_COLUMNS else close(x, y)
            if not same:
                problems.append(f"log: t = {b.get('t_s')} s: {column} = {a[column]}, golden {b.get(column)}")
    return problems


def update(run_dir, golden_dir):
    os.makedirs(golden_dir, exist_ok=True)
    with open(os.path.join(run_dir, "metrics.json")) as f:
        metrics = json.load(f)
    for key in VOLATILE_KEYS:
        metrics.pop(key, None)
    with open(os.path.join(golden_dir, "metrics.json"), "w") as f:
        json.dump(metrics, f, indent=1, sort_keys=True)
        f.write("\n")
    with open(os.path.join(golden_dir, "log_sampled.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=LOG_COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(sampled_log(run_dir))


def main(argv):
    if len(argv) != 4 or argv[1] not in ("compare", "update"):
        print(__doc__, file=sys.stderr)
        return 2
    _, mode, run_dir, golden_dir = argv
    if mode == "update":
        update(run_dir, golden_dir)
        print(f"golden: wrote {golden_dir}")
        return 0
    problems = compare(run_dir, golden_dir)
    if problems:
        print(f"golden: {golden_dir}: {len(problems)} values moved beyond tolerance "
              f"(abs {ABS_TOL} + rel {REL_TOL}); if intended, run scripts/update-golden and "
              "review the diff:", file=sys.stderr)
        for line in problems[:40]:
            print("  " + line, file=sys.stderr)
        if len(problems) > 40:
            print(f"  ... and {len(problems) - 40} more", file=sys.stderr)
        return 1
    print(f"golden: {golden_dir}: unchanged")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
