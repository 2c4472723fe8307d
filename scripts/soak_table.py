"""Success table of an envelope soak batch (scripts/soak): per draw kind (nominal, contact_loss)
the runs, completed missions, coverage >= 90 %, each other outcome with its runs; with check=1 the
exit status says whether the envelope targets (docs/results/envelope.md) hold."""
import json
import os
import sys


def load_runs(batch_dir):
    runs = []
    for name in sorted(os.listdir(batch_dir)):
        path = os.path.join(batch_dir, name, "metrics.json")
        failure = os.path.join(batch_dir, name, "run_failure.json")
        if os.path.exists(path):
            with open(path) as f:
                m = json.load(f)
        elif os.path.exists(failure):
            with open(failure) as f:
                m = json.load(f)
            m.setdefault("mission_outcome", "crashed")
        else:
            continue
        m["dir"] = name
        m["kind"] = "contact_loss" if "-contact_loss-" in m.get("name", name) else "nominal"
        runs.append(m)
    return runs


def main():
    batch_dir, check = sys.argv[1], sys.argv[2] == "1"
    runs = load_runs(batch_dir)
    ok = True
    print(f"| draws | runs | completed | coverage >= 90 % | sim failed | other outcomes |")
    print(f"|---|---|---|---|---|---|")
    for kind, target in (("nominal", 98.0), ("contact_loss", 95.0)):
        group = [r for r in runs if r["kind"] == kind]
        if not group:
            continue
        completed = [r for r in group if r.get("mission_outcome") == "completed"]
        covered = [r for r in completed if (r.get("coverage_pct") or 0.0) >= 90.0]
        failed = [r for r in group if r.get("status") != "ok"]
        others = {}
        for r in group:
            outcome = r.get("mission_outcome", "?")
            if outcome != "completed":
                others.setdefault(outcome, []).append(r["dir"])
        pct = 100.0 * len(completed) / len(group)
        cov_pct = 100.0 * len(covered) / len(group)
        other_text = "; ".join(f"{k}: {len(v)}" for k, v in sorted(others.items())) or "-"
        print(f"| {kind} | {len(group)} | {len(completed)} ({pct:.1f} %) | {len(covered)} "
              f"({cov_pct:.1f} %) | {len(failed)} | {other_text} |")
        if pct < target or failed or (kind == "nominal" and cov_pct < 95.0):
            ok = False
    print()
    for r in runs:
        if r.get("mission_outcome") != "completed" or r.get("status") != "ok":
            reason = (r.get("failure") or {}).get("reason", "") if isinstance(r.get("failure"), dict) else ""
            print(f"not completed: {r['dir']}: {r.get('mission_outcome')} {reason}".rstrip())
    print(f"\nsoak: {len(runs)} runs in {batch_dir}")
    if check and not ok:
        print("soak: FAILED the targets (nominal >= 98 % completed and >= 95 % with coverage "
              ">= 90 %, contact loss >= 95 % completed, no failed run)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
