#!/usr/bin/env python3
"""Round trips of a simulated run through rosbag2 bags (docs/rosbag.md "Round trips").

    check_round_trips.py TACSIM REPO OUT

Per case (the five paper sets, a slip fault, a dual-ball run with estimator.fusion dual_ball):
`tacsim run` -> `tacsim export --rosbag` (sqlite3 and MCAP) -> `tacsim replay BAG` reproduces the
run's own estimate (est_valid and est_slip equal, p_SO, p_SB and gamma_SB within 1e-9), both
storages give the same replay byte for byte (and, dual-ball, a replay that leaves out
/trackballX13/position differs), and `tacsim replay LOG.csv --check-identical` of the
run's log.csv and of the bag replay's log.csv reproduce their estimates bit for bit. Exit 1 on any
difference, naming the case, the file and the first row.
"""
import csv
import os
import shutil
import subprocess
import sys

TOLERANCE_M = 1e-9
ESTIMATE_VECTORS = [
    ("est_p_SO_x", "est_p_SO_y", "est_p_SO_z"),
    ("est_p_SB_x", "est_p_SB_y", "est_p_SB_z"),
    ("est_gamma_SB_rad",),
]
REPLAY_FILES = ["log.csv", "events.csv", "tcp_est.tum", "body_est.tum"]


def cases(repo):
    paper = os.path.join(repo, "scenarios", "paper")
    out = [(name[:-5], os.path.join(paper, name), [])
           for name in sorted(os.listdir(paper)) if name.endswith(".yaml")]
    out.append(("slip", os.path.join(repo, "scenarios", "faults", "slip.yaml"), []))
    out.append(("dual_ball", os.path.join(repo, "scenarios", "dual_ball", "slip_line0_sev03.yaml"),
                ["--set", "estimator.fusion=dual_ball"]))
    return out


def tacsim(binary, *args):
    result = subprocess.run([binary, *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    if result.returncode != 0:
        raise AssertionError("tacsim " + " ".join(args) + ": exit " + str(result.returncode) +
                             "\n" + result.stdout)
    return result.stdout


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def compare_estimates(flown, replayed, what):
    """The first difference of the estimate columns, or None."""
    if len(flown) != len(replayed):
        return f"{what}: {len(replayed)} rows, the run has {len(flown)}"
    for i, (a, b) in enumerate(zip(flown, replayed)):
        for column in ("est_valid", "est_slip"):
            if a[column] != b[column]:
                return f"{what}: row {i} (t = {a['t_s']} s): {column} {b[column]} != {a[column]}"
        for vector in ESTIMATE_VECTORS:
            error = sum((float(a[c]) - float(b[c])) ** 2 for c in vector) ** 0.5
            if not error <= TOLERANCE_M:
                return f"{what}: row {i} (t = {a['t_s']} s): {vector[0]} differs by {error:g}"
    return None


def check_case(binary, name, scenario, overrides, out):
    """Runs one case; returns its failures and a summary line."""
    failures = []
    run = os.path.join(out, "run")
    tacsim(binary, "run", scenario, "--out", run, *overrides)
    flown = rows(os.path.join(run, "log.csv"))
    valid = sum(r["est_valid"] == "1" for r in flown)
    slips = sum(r["est_slip"] != "0" for r in flown)
    if valid == 0:
        failures.append(f"{name}: the run has no estimate (no contact phase)")
    if name == "dual_ball" and slips == 0:
        failures.append(f"{name}: the dual-ball estimator flagged no slip, X13 is not exercised")
    replays = {}
    for storage in ("sqlite3", "mcap"):
        bag = os.path.join(out, "bag_" + storage)
        tacsim(binary, "export", run, "--rosbag", bag, "--storage", storage)
        info = tacsim(binary, "bag", "info", bag)
        if "/trackballX13/position" not in info:
            failures.append(f"{name}: {bag} has no /trackballX13/position")
        replayed = os.path.join(out, "replay_" + storage)
        tacsim(binary, "replay", bag, "--scenario", os.path.join(run, "scenario.yaml"), "--out",
               replayed)
        replays[storage] = replayed
        difference = compare_estimates(flown, rows(os.path.join(replayed, "log.csv")),
                                       f"{name}: replay of the {storage} bag")
        if difference:
            failures.append(difference)
    if name == "dual_ball":  # the comparison sees a replay that ignores X13
        mapping = os.path.join(out, "without_x13.yaml")
        with open(mapping, "w") as f:
            f.write("trackball_x13: {topic: null}\n")
        blind = os.path.join(out, "replay_without_x13")
        tacsim(binary, "replay", os.path.join(out, "bag_sqlite3"), "--scenario",
               os.path.join(run, "scenario.yaml"), "--mapping", mapping, "--out", blind)
        if not compare_estimates(flown, rows(os.path.join(blind, "log.csv")), name):
            failures.append(f"{name}: a replay without X13 gives the same estimate")
    for file in REPLAY_FILES:
        with open(os.path.join(replays["sqlite3"], file), "rb") as a, \
                open(os.path.join(replays["mcap"], file), "rb") as b:
            if a.read() != b.read():
                failures.append(f"{name}: {file} of the sqlite3 and the MCAP replay differ")
    # log.csv -> replay: the run's own log and the bag replay's log reproduce bit for bit
    for label, log in (("run", os.path.join(run, "log.csv")),
                       ("bag replay", os.path.join(replays["sqlite3"], "log.csv"))):
        again = os.path.join(out, "again_" + label.replace(" ", "_"))
        try:
            tacsim(binary, "replay", log, "--out", again, "--check-identical")
        except AssertionError as e:
            failures.append(f"{name}: replay of the {label}'s log.csv: {e}")
    summary = f"{name}: {len(flown)} rows, {valid} with an estimate, {slips} with slip flagged"
    return failures, summary


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    binary, repo, out = sys.argv[1:]
    shutil.rmtree(out, ignore_errors=True)
    failures = []
    for name, scenario, overrides in cases(repo):
        try:
            found, summary = check_case(binary, name, scenario, overrides, os.path.join(out, name))
        except AssertionError as e:
            found, summary = [f"{name}: {e}"], f"{name}: failed"
        failures += found
        print(summary + (": ok" if not found else ": FAILED"), flush=True)
    for failure in failures:
        print("FAIL: " + failure, file=sys.stderr)
    if failures:
        return 1
    print("round trips: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
