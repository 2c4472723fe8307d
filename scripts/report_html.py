#!/usr/bin/env python3
"""The report pages: report.html of a batch, a run or a sweep folder, written by `tacsim report`
(and by batch, merge and sweep when they draw their figures) after the figures, in the same
plotting process (plot_report.py).

- batch: Table II beside the paper's values, the mission outcomes, the batch's failed runs, the
  calibrations, the report's figures, and one row per run linking to its own page,
  <run>/report.html, which shows the run's metrics, fault windows, events, figures and its video
  when the folder holds an .mp4;
- run: that run page, with the report's tables and figures of the run;
- sweep: the map(s) and the per-point table, each point's runs linked.

Every number comes from summary.json, metrics.json or sweep.csv, and each numeric cell of their
tables carries its source (data-key="FILE#path/in/it", FILE relative to the page; data-value, the
exact value) so a test can compare them. The pages are self-contained: inline
CSS, no scripts, no fonts or anything fetched; images, videos and files by relative links.

usage: report_html.py batch|run|sweep OUT_DIR [--source DIR]
"""
import argparse
import csv
import glob
import html
import json
import os
import sys

from plot_common import fault_windows

STYLE = """
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1250px; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.86em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }
th { background: #eee; } td.text, th.text { text-align: left; }
tr.total td { font-weight: bold; } tr.bad td { background: #fde8e8; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.85em; color: #555; } .note { color: #555; font-size: 0.9em; }
video { max-width: 100%; } .wide { overflow-x: auto; } .wide td { white-space: nowrap; }
"""

# Table II columns: (header, key path in a summary.json scenario, decimals)
TABLE2 = (
    ("N", "n", 0), ("yaw mean [deg]", "yaw_error_deg.mean", 2), ("min", "yaw_error_deg.min", 2),
    ("max", "yaw_error_deg.max", 2), ("std", "yaw_error_deg.std", 2),
    ("coverage [%]", "coverage_pct_mean", 1), ("paper N", "paper.n", 0),
    ("paper mean", "paper.yaw_error_deg.mean", 2), ("paper min", "paper.yaw_error_deg.min", 2),
    ("paper max", "paper.yaw_error_deg.max", 2), ("paper std", "paper.yaw_error_deg.std", 2),
    ("paper coverage [%]", "paper.coverage_pct_mean", 1),
)
FIGURES = (
    ("fig6_track_errors.png", "Fig. 6: on/off-track error per segment length"),
    ("fig7_wall_paths.png", "Fig. 7: paths on the wall, stations along the nominal path"),
    ("fig8_body_error.png", "Fig. 8: body error against the distance travelled"),
    ("fig9_yaw.png", "Fig. 9: yaw and theta over time, one run"),
    ("fig10_top_view.png", "Fig. 10: top view, one run"),
    ("feedback_paths.png", "the commanded path, the true TCP and the estimate, per run"),
)
RUN_FIGURES = (
    ("run_timeline.svg", "the flight over time: yaw, theta (failed reads marked), track errors, "
                         "TCP error, spring; fault windows shaded, true slip hatched"),
    ("run_paths.svg", "top view and the path on the wall"),
)


def esc(value):
    return html.escape(str(value), quote=True)


def lookup(obj, path):
    """obj[a][b]... for the dotted path; None when a part is missing or null."""
    for part in path.split("."):
        if not isinstance(obj, dict) or obj.get(part) is None:
            return None
        obj = obj[part]
    return obj


def num_cell(value, decimals, key=None):
    """A numeric cell; with `key` ("FILE#path/in/it", FILE relative to the page; a JSON path, or
    row/column of a CSV) it carries its source and the exact value. '-' for a missing value."""
    if value is None or value == "":
        return "<td>-</td>"
    text = f"{float(value):.{decimals}f}"
    if key is None:
        return f"<td>{text}</td>"
    return f'<td data-key="{esc(key)}" data-value="{esc(value)}">{text}</td>'


def text_cell(value):
    return f'<td class="text">{esc(value)}</td>'


def table(headers, rows, cls=None):
    """rows: lists of ready <td> strings (or (tr class, cells))."""
    head = "".join(f'<th class="text">{esc(h)}</th>' if i == 0 else f"<th>{esc(h)}</th>"
                   for i, h in enumerate(headers))
    body = []
    for row in rows:
        tr_class, cells = row if isinstance(row, tuple) else (None, row)
        attr = f' class="{tr_class}"' if tr_class else ""
        body.append(f"<tr{attr}>{''.join(cells)}</tr>")
    attr = f' class="{cls}"' if cls else ""
    return f"<table{attr}><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def link(target, page_dir, text):
    return f'<a href="{esc(os.path.relpath(target, page_dir))}">{esc(text)}</a>'


def figures(entries, folder, page_dir):
    """<figure>s of the images of `entries` that exist in `folder`."""
    out = []
    for name, caption in entries:
        path = os.path.join(folder, name)
        if os.path.exists(path):
            rel = esc(os.path.relpath(path, page_dir))
            out.append(f'<figure><a href="{rel}"><img src="{rel}" alt="{esc(name)}"></a>'
                       f"<figcaption>{esc(caption)}</figcaption></figure>")
    return "".join(out) or '<p class="note">No figures drawn.</p>'


def files(names, folder, page_dir):
    present = [link(os.path.join(folder, n), page_dir, n) for n in names
               if os.path.exists(os.path.join(folder, n))]
    return f"<p>Files: {', '.join(present)}</p>" if present else ""


def page(title, body):
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{esc(title)}</title><style>{STYLE}</style></head>"
            f"<body><h1>{esc(title)}</h1>{body}</body></html>\n")


def write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


# ---- batch ---------------------------------------------------------------------------------

def table2(summary):
    groups = [(f"scenarios/{i}", g) for i, g in enumerate(summary.get("scenarios", []))]
    if summary.get("total"):
        groups.append(("total", summary["total"]))
    rows = []
    for key, g in groups:
        cells = [text_cell(g.get("name", "")), text_cell(g.get("paper_set") or "-")]
        cells += [num_cell(lookup(g, path), dec, f"summary.json#{key}/{path.replace('.', '/')}") for _, path, dec in TABLE2]
        cells.append(num_cell(len(g.get("failed", [])), 0, f"summary.json#{key}/failed/length"))
        rows.append(("total" if key == "total" else None, cells))
    headers = ["scenario", "paper set"] + [h for h, _, _ in TABLE2] + ["not scored"]
    return table(headers, rows, "table2")


def outcomes_table(summary):
    groups = [(f"scenarios/{i}", g) for i, g in enumerate(summary.get("scenarios", []))]
    if summary.get("total"):
        groups.append(("total", summary["total"]))
    # the outcomes besides completed, which has its own column
    names = sorted({o for _, g in groups for o in g.get("mission_outcomes", {})} - {"completed"})
    rows = []
    for key, g in groups:
        cells = [text_cell(g.get("name", "")), num_cell(g.get("runs"), 0, f"summary.json#{key}/runs"),
                 num_cell(g.get("completed"), 0, f"summary.json#{key}/completed")]
        cells += [num_cell(g.get("mission_outcomes", {}).get(o, 0), 0,
                           f"summary.json#{key}/mission_outcomes/{o}") for o in names]
        bad = g.get("completed") != g.get("runs")
        rows.append(("total" if key == "total" else ("bad" if bad else None), cells))
    return table(["scenario", "runs", "completed"] + names, rows, "outcomes")


def batch_section(summary):
    batch = summary.get("batch")
    if not batch:
        return ""
    counts = ", ".join(f"{batch.get(k)} {k.replace('_', ' ')}"
                       for k in ("runs", "complete", "ok", "missions_completed"))
    out = f"<h2>Batch</h2><p>{esc(counts)}.</p>"
    failed = [[text_cell(f.get("dir")), text_cell(f.get("status")), text_cell(f.get("reason"))]
              for f in batch.get("failed", [])]
    if failed:
        out += "<p>Failed runs:</p>" + table(["run", "status", "reason"], failed, "failed")
    return out


def calibration_section(summary):
    rows = []
    for key, label in (("calibration", "calibrated"),
                       ("calibration_functional", "calibrated, functional windows"),
                       ("calibration_physical_truth", "calibrated, physical truth")):
        fit = summary.get(key)
        if fit:
            rows.append([text_cell(label), num_cell(fit.get("k_scale"), 4, f"summary.json#{key}/k_scale"),
                         num_cell(fit.get("phi_offset_deg"), 3, f"summary.json#{key}/phi_offset_deg"),
                         num_cell(fit.get("segments"), 0, f"summary.json#{key}/segments")])
    if not rows:
        return ""
    return ("<h2>Calibrations</h2>" +
            table(["variant", "k_scale", "phi_offset_deg", "segments"], rows, "calibration"))


def runs_table(summary, source, out):
    rows = []
    for i, run in enumerate(summary.get("runs", [])):
        name = run.get("dir", "")
        page_dir = os.path.join(out, name)
        run_dir = os.path.join(source, name)
        page_link = (link(os.path.join(page_dir, "report.html"), out, name)
                     if os.path.exists(os.path.join(page_dir, "report.html")) else esc(name))
        videos = sorted(glob.glob(os.path.join(run_dir, "*.mp4")))
        cells = [f'<td class="text">{page_link}</td>', text_cell(run.get("scenario", "")),
                 num_cell(run.get("seed"), 0, f"summary.json#runs/{i}/seed"),
                 text_cell("yes" if run.get("scored") else "no"),
                 text_cell(run.get("mission_outcome") or "-"),
                 num_cell(run.get("coverage_pct"), 1, f"summary.json#runs/{i}/coverage_pct"),
                 text_cell(run.get("failure") or ""),
                 '<td class="text">' + " ".join(link(v, out, os.path.basename(v))
                                                for v in videos) + "</td>"]
        bad = not run.get("scored") or run.get("mission_outcome") not in (None, "completed")
        rows.append(("bad" if bad else None, cells))
    headers = ["run", "scenario", "seed", "scored", "mission outcome", "coverage [%]", "not scored",
               "video"]
    return table(headers, rows, "runs")


def summary_sections(summary, out):
    return ("<h2>Table II: yaw error and coverage</h2>"
            '<p class="note">Yaw error: per run the mean over the contact phase, then mean, min, '
            "max and std across the scored runs; coverage: the mean of the runs' coverage. The "
            "paper's values (Schuster et al., IROS 2024) beside ours for the paper's sets.</p>"
            + table2(summary) + "<h2>Mission outcomes</h2>" + outcomes_table(summary)
            + batch_section(summary) + calibration_section(summary)
            + "<h2>Figures</h2>" + figures(FIGURES, os.path.join(out, "plots"), out)
            + files(["summary.md", "summary.csv", "summary.json", "summary_track_errors.csv",
                     "report.log", "batch.json"], out, out))


def batch_page(out, source):
    summary = load_json(os.path.join(out, "summary.json"))
    runs = summary.get("runs", [])
    for run in runs:
        name = run.get("dir", "")
        run_page(os.path.join(out, name), os.path.join(source, name), back=True)
    body = (summary_sections(summary, out) + f"<h2>Runs ({len(runs)})</h2>"
            '<p class="note">Each run links to its own page: its metrics, fault windows, events, '
            "figures and video.</p>" + runs_table(summary, source, out))
    write(os.path.join(out, "report.html"), page(f"tacsim report: {os.path.basename(out)}", body))


# ---- one run -------------------------------------------------------------------------------

RUN_METRICS = (
    ("coverage [%]", "coverage_pct", 1), ("yaw error mean [deg]", "yaw_error_deg.mean", 3),
    ("yaw error min [deg]", "yaw_error_deg.min", 3), ("yaw error max [deg]", "yaw_error_deg.max", 3),
    ("yaw error std [deg]", "yaw_error_deg.std", 3), ("in-contact rows", "yaw_error_deg.n", 0),
    ("t_c [s]", "t_contact_s", 2), ("true path [m]", "path_length_true_m", 3),
    ("odometry path [m]", "path_length_odom_m", 3), ("final TCP error [m]", "tcp_error_final_m", 4),
    ("body error rms [m]", "body_error_m.rms", 4),
    ("coverage, physical truth [%]", "physical_truth.coverage_pct", 1),
)


def run_metrics_table(metrics, source):
    """`source`: metrics.json relative to the page."""
    rows = [[text_cell("status"), text_cell(metrics.get("status", "?"))],
            [text_cell("mission outcome"), text_cell(metrics.get("mission_outcome", "-"))],
            [text_cell("seed"), num_cell(metrics.get("seed"), 0, f"{source}#seed")]]
    for label, path, dec in RUN_METRICS:
        rows.append([text_cell(label), num_cell(lookup(metrics, path), dec, f"{source}#{path.replace('.', '/')}")])
    failure = metrics.get("failure")
    if isinstance(failure, dict):
        rows.append([text_cell("failure"), text_cell(failure.get("reason", ""))])
    return table(["metric", "value"], rows, "metrics")


def track_table(metrics, source):
    rows = []
    for length in sorted((metrics.get("on_track_pct") or {}), key=float):
        on = metrics["on_track_pct"][length]
        off = (metrics.get("off_track_pct") or {}).get(length, {})
        key = f"{source}#%s_track_pct/{length}/%s"
        cells = [text_cell(length), num_cell(on.get("n"), 0, key % ("on", "n"))]
        cells += [num_cell(on.get(q), 2, key % ("on", q)) for q in ("p10", "p50", "p90")]
        cells += [num_cell(off.get(q), 2, key % ("off", q)) for q in ("p10", "p50", "p90")]
        rows.append(cells)
    headers = ["l [m]", "n", "on p10", "on p50", "on p90", "off p10", "off p50", "off p90"]
    return table(headers, rows, "track")


def events_tables(run_dir):
    path = os.path.join(run_dir, "events.csv")
    if not os.path.exists(path):
        return '<p class="note">No events.csv.</p>'
    with open(path, newline="") as f:
        events = list(csv.DictReader(f))
    t_end = float(events[-1]["t_s"]) if events else 0.0
    windows = [[text_cell(f"faults[{i}]"), text_cell(kind), num_cell(start, 2), num_cell(stop, 2)]
               for i, kind, start, stop in fault_windows(path, t_end)]
    out = "<h2>Fault windows</h2>" + (table(["fault", "type", "start [s]", "stop [s]"], windows,
                                            "faults") if windows else "<p>None.</p>")
    rows = [[num_cell(e["t_s"], 2), text_cell(e["type"]), text_cell(e.get("detail", ""))]
            for e in events]
    return out + "<h2>Events</h2>" + table(["t [s]", "event", "detail"], rows, "events")


def run_body(page_dir, run_dir, back):
    metrics_path = os.path.join(run_dir, "metrics.json")
    metrics = load_json(metrics_path)
    source = os.path.relpath(metrics_path, page_dir)
    nav = link(os.path.join(page_dir, "..", "report.html"), page_dir, "back to the batch") if back else ""
    videos = sorted(glob.glob(os.path.join(run_dir, "*.mp4")))
    video = "".join(f'<h2>Video</h2><video controls preload="none" src="'
                    f'{esc(os.path.relpath(v, page_dir))}"></video><p>'
                    f"{link(v, page_dir, os.path.basename(v))}</p>" for v in videos)
    return (f"<p>{nav}</p>" + run_metrics_table(metrics, source) + "<h2>Figures</h2>"
            + figures(RUN_FIGURES, os.path.join(page_dir, "plots"), page_dir) + video
            + "<h2>Track errors (as flown) [% of the segment length]</h2>" + track_table(metrics, source)
            + events_tables(run_dir)
            + files(["metrics.json", "scenario.yaml", "events.csv", "log.csv", "run.log",
                     "run_failure.json", "model.xml"], run_dir, page_dir))


def run_page(page_dir, run_dir, back, extra=""):
    os.makedirs(page_dir, exist_ok=True)
    body = run_body(page_dir, run_dir, back) + extra
    write(os.path.join(page_dir, "report.html"), page(f"run {os.path.basename(run_dir)}", body))


# ---- sweep ---------------------------------------------------------------------------------

SWEEP_COLUMNS = (("runs", 0), ("ok", 0), ("failed", 0), ("missing", 0), ("completed", 0),
                 ("completed_pct", 1), ("coverage_pct_mean", 2), ("coverage_pct_std", 2),
                 ("yaw_error_mean_deg_mean", 3), ("yaw_error_mean_deg_std", 3),
                 ("on_track_0.1_p50_mean", 2), ("on_track_0.1_p50_std", 2))
OUTCOMES = ("approach_timeout", "align_timeout", "recovery_failed", "duration_elapsed",
            "sim_failed")


def sweep_page(out):
    manifest = load_json(os.path.join(out, "batch.json"))
    sweep = manifest.get("sweep") or {}
    axes = [str(a) for a in sweep.get("axes") or []]
    with open(os.path.join(out, "sweep.csv"), newline="") as f:
        points = list(csv.DictReader(f))
    shown = [c for c in OUTCOMES if any(p.get(c, "0") not in ("0", "") for p in points)]
    rows = []
    for k, p in enumerate(points):
        key = f"sweep.csv#{k}/%s"  # row k of sweep.csv, by column
        cells = [num_cell(p["point"], 0, key % "point")] + [text_cell(p.get(a, "")) for a in axes]
        cells += [num_cell(p.get(c), dec, key % c) for c, dec in SWEEP_COLUMNS]
        cells += [num_cell(p.get(c), 0, key % c) for c in shown]
        cells.append(text_cell(p.get("failure", "")))
        runs = sorted(glob.glob(os.path.join(out, f"p{int(p['point']):03d}-*", "metrics.json")))
        cells.append('<td class="text">' + " ".join(
            link(r, out, os.path.basename(os.path.dirname(r))) for r in runs) + "</td>")
        bad = p.get("failed") != "0" or p.get("completed") != p.get("runs")
        rows.append(("bad" if bad else None, cells))
    headers = ["point"] + axes + [c for c, _ in SWEEP_COLUMNS] + shown + ["failure", "runs (metrics)"]
    maps = [(os.path.basename(m), f"map of {os.path.basename(m)[6:-4]}")
            for m in sorted(glob.glob(os.path.join(out, "plots", "sweep_*.png")))]
    body = (f"<p>{esc(sweep.get('design', ''))} design over {len(axes)} axes, {len(points)} points."
            " Mean and std over each point's ok runs; red rows: a run failed or a mission did not"
            " complete.</p><h2>Map</h2>" + figures(maps, os.path.join(out, "plots"), out)
            + '<h2>Points</h2><div class="wide">' + table(headers, rows, "sweep") + "</div>"
            + files(["sweep.csv", "sweep.md", "batch.json"], out, out))
    write(os.path.join(out, "report.html"), page(f"sweep {sweep.get('name', os.path.basename(out))}",
                                                 body))


def load_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def main(argv=None):
    parser = argparse.ArgumentParser(usage=__doc__)
    parser.add_argument("kind", choices=("batch", "run", "sweep"))
    parser.add_argument("out")
    parser.add_argument("--source", default=None)
    args = parser.parse_args(argv)
    out = os.path.abspath(args.out)
    source = os.path.abspath(args.source or args.out)
    if args.kind == "sweep":
        sweep_page(out)
    elif args.kind == "batch":
        batch_page(out, source)
    else:
        summary = load_json(os.path.join(out, "summary.json"))
        run_page(out, source, back=False, extra=summary_sections(summary, out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
