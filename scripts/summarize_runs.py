#!/usr/bin/env python3
"""Table II-style summary of the run folders under a campaign folder (markdown on stdout).

Per scenario: N runs, failed runs, yaw error (per-run mean over the contact phase) mean/min/max/std
across runs, and mean coverage, next to the paper's Table II values where the scenario reproduces
a paper set (its `paper_set:` key).
"""
import json
import statistics
import sys
from pathlib import Path

PAPER = {  # Table II: N, yaw error mean, min, max, std [deg], mean coverage [%]
    "set1": (7, 5.5, 1.8, 11.9, 4.3, 99.9),
    "set2": (8, 2.8, 0.9, 5.2, 1.7, 100.0),
    "set3": (4, -3.3, -3.7, -3.0, 0.3, 60.1),
    "set4": (7, 2.0, -3.1, 4.3, 2.4, 83.1),
    "set5": (6, 5.3, -1.2, 14.5, 6.9, 93.3),
}


def paper_set_of(run_dir: Path) -> str:
    scenario = run_dir / "scenario.yaml"
    if scenario.exists():
        for line in scenario.read_text().splitlines():
            if line.startswith("paper_set:"):
                return line.split(":", 1)[1].split("#")[0].strip().strip("'\"")
    return ""


def main() -> int:
    root = Path(sys.argv[1])
    groups = {}
    for metrics_path in sorted(root.glob("*/metrics.json")):
        metrics = json.loads(metrics_path.read_text())
        key = metrics["name"]
        groups.setdefault(key, {"runs": [], "paper_set": paper_set_of(metrics_path.parent)})
        groups[key]["runs"].append(metrics)
    print("| scenario | N | failed | yaw err mean | min | max | std | coverage % | paper (N, mean, min, max, std, coverage) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, group in groups.items():
        runs = group["runs"]
        ok = [r for r in runs if r["status"] == "ok" and r.get("t_contact_s") is not None]
        yaw = [r["yaw_error_deg"]["mean"] for r in ok]
        cov = [r["coverage_pct"] for r in ok]
        paper = PAPER.get(group["paper_set"])
        paper_text = ", ".join(f"{v:g}" for v in paper) if paper else ""
        if yaw:
            std = statistics.stdev(yaw) if len(yaw) > 1 else 0.0
            print(f"| {name} | {len(runs)} | {len(runs) - len(ok)} | {statistics.mean(yaw):.2f} | "
                  f"{min(yaw):.2f} | {max(yaw):.2f} | {std:.2f} | {statistics.mean(cov):.1f} | {paper_text} |")
        else:
            print(f"| {name} | {len(runs)} | {len(runs)} | | | | | | {paper_text} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
