"""Shared helpers of the report plots (scripts/plot_*.py), run by `tacsim report`.

Each plot script reads one CSV written by the C++ report (plots/data/*.csv) and writes one PNG
(a campaign figure) or SVG (a run's own figures, for its report page). The numbers come from the C++ metrics; these scripts only draw. Debian's python3-matplotlib and
python3-numpy are enough.
"""
import argparse
import csv
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)
import matplotlib.transforms as mtransforms  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

# Titles at a fixed height above the axes: the automatic placement measures every axis' tick
# labels on each draw, also on the axes without a title.
plt.rcParams["axes.titley"] = 1.0
# SVG text stays text (the browser draws it: no glyph outlines, a quarter of the file), and the
# element ids are the same in every run, so a figure drawn twice is the same file.
plt.rcParams["svg.fonttype"] = "none"
plt.rcParams["svg.hashsalt"] = "tacsim"


def _remember_svg_text_metrics():
    """matplotlib's SVG renderer measures every text anew in each file (its metrics cache is keyed
    by the renderer, and the SVG backend makes one a file), though a string's size in a font does
    not change: a campaign measures the same tick labels and legend entries in every run, a
    sixth of a run's figures. Remembers them for this process."""
    from matplotlib.backends.backend_svg import RendererSVG

    measure = RendererSVG.get_text_width_height_descent
    known = {}

    def remembered(renderer, text, prop, ismath):
        key = (text, hash(prop), ismath)  # FontProperties hashes all that sets a text's size
        if key not in known:
            known[key] = measure(renderer, text, prop, ismath)
        return known[key]

    RendererSVG.get_text_width_height_descent = remembered


_remember_svg_text_metrics()


def read_csv(path):
    """Columns of a CSV as a dict of lists of strings (header names as keys)."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        columns = {name: [] for name in reader.fieldnames or []}
        for row in reader:
            for name in columns:
                columns[name].append(row[name])
    return columns


def floats(values):
    return np.array([float(v) for v in values], dtype=float)


def save(fig, path, rect=None):
    """Writes the PNG (dpi 120) or SVG (by the name's ending); `rect`: the tight-layout box,
    leaving room for a figure legend. No bbox_inches="tight": tight_layout already makes room for
    the labels and legends, and the cropping draws the whole figure once more (a third of a
    campaign figure's time)."""
    fig.tight_layout(rect=rect)
    save_as_is(fig, path, dpi=120)
    plt.close(fig)


def save_as_is(fig, path, dpi="figure"):
    """savefig without a date in an SVG (the same figure is the same file); the dpi only sets a
    PNG's size. PNGs at zlib's fastest level: the default cost the six campaign figures 7 % more
    CPU (1.62 against 1.51 s) for files about a tenth smaller."""
    if path.endswith(".svg"):
        fig.savefig(path, dpi=dpi, metadata={"Date": None})
    else:
        fig.savefig(path, dpi=dpi, pil_kwargs={"compress_level": 1})


def empty_figure(path, text):
    """A placeholder figure when there is nothing to draw, so the report always has its figures."""
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.text(0.5, 0.5, text, ha="center", va="center")
    ax.set_axis_off()
    save(fig, path)


# A percentile band or a median is drawn only where at least this many runs contribute (fewer:
# the runs are drawn one by one, or the station is left out); every figure shows the count.
MIN_RUNS = 5
# A run is set apart (drawn thin grey, named in the legend, out of the bands) when its contact
# phase failed: less than this fraction of its contact-phase rows in contact ...
MIN_CONTACT_FRACTION = 0.8
# ... or its true path is more than this factor longer (or shorter) than its group's median
PATH_LENGTH_FACTOR = 1.5


def read_runs(data_path, name="figure_runs.csv"):
    """The per-run table written beside the figure data (plots/data/figure_runs.csv): a dict
    run -> row (strings), empty when the file is missing (an older report)."""
    path = os.path.join(os.path.dirname(os.path.abspath(data_path)), name)
    if not os.path.exists(path):
        return {}
    table = read_csv(path)
    return {run: {k: table[k][i] for k in table} for i, run in enumerate(table.get("run", []))}


def set_apart(runs):
    """Runs to draw apart from the bands: {run: reason}. `runs` as read_runs returns it."""
    apart = {}
    groups = {}
    for run, row in runs.items():
        groups.setdefault(row.get("group", ""), []).append(float(row["path_true_m"]))
    for run, row in runs.items():
        contact = float(row.get("contact_fraction", 1.0))
        true_m = float(row["path_true_m"])
        median = float(np.median(groups[row.get("group", "")]))
        if contact < MIN_CONTACT_FRACTION:
            apart[run] = f"in contact {contact * 100:.0f} % of the phase"
        elif median > 0 and not (1 / PATH_LENGTH_FACTOR <= true_m / median <= PATH_LENGTH_FACTOR):
            apart[run] = f"true path {true_m:.2f} m vs median {median:.2f} m"
    return apart


def short_run(name):
    """set1_line_0deg-seed105 -> set1 seed105"""
    head, _, seed = name.partition("-")
    return f"{head.split('_')[0]} {seed}" if seed else name


def apart_label(apart):
    """Legend text naming the set-apart runs."""
    names = ", ".join(short_run(r) for r in sorted(apart))
    return f"set apart ({len(apart)}): {names}"


def resample_runs(run, s, values, grid):
    """Each run's value at the grid points of its (non-decreasing) path parameter s: the first
    sample at or after each grid point within the run's range, NaN beyond it.
    Returns a (runs, len(grid)) array per name in `values` and the run names."""
    names = list(dict.fromkeys(run))
    run = np.asarray(run)
    out = {key: np.full((len(names), len(grid)), np.nan) for key in values}
    for k, name in enumerate(names):
        sel = run == name
        s_run = s[sel]
        idx = np.searchsorted(s_run, grid, side="left")
        ok = (idx < len(s_run)) & (grid <= s_run.max() + 1e-9)
        for key, v in values.items():
            out[key][k, ok] = v[sel][idx[ok]]
    return out, names


def run_percentiles(matrix, quantiles=(10, 25, 50, 75, 90), min_runs=None):
    """Percentiles over runs (rows) per column where at least min_runs (MIN_RUNS) runs have a
    value, NaN elsewhere; returns (dict q -> array, count per column)."""
    min_runs = MIN_RUNS if min_runs is None else min_runs
    count = np.sum(~np.isnan(matrix), axis=0)
    stats = {q: np.full(matrix.shape[1], np.nan) for q in quantiles}
    for c in np.nonzero(count >= min_runs)[0]:
        column = matrix[~np.isnan(matrix[:, c]), c]
        for q in quantiles:
            stats[q][c] = np.percentile(column, q)
    return stats, count


def count_axis(ax, x, count, total, xlabel=None, step=True):
    """A thin axis of the runs contributing per station, with the MIN_RUNS line."""
    if step:
        ax.step(x, count, where="mid", color="0.3", linewidth=1.0)
    else:
        ax.plot(x, count, ".", color="0.3", markersize=3)
    ax.axhline(MIN_RUNS, color="r", linestyle=":", linewidth=0.8)
    ax.set_ylim(0, max(total, MIN_RUNS) * 1.15 + 0.5)
    ax.set_ylabel("runs", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(True, linewidth=0.3)
    ax.text(0.99, 0.92, f"bands need >= {MIN_RUNS} runs (red)", transform=ax.transAxes,
            ha="right", va="top", fontsize=7, color="r")
    if xlabel:
        ax.set_xlabel(xlabel)


def percentile_bands(x, y, bin_width):
    """Median and 10/25/75/90 percentiles of y in bins of x; returns (centres, dict)."""
    if len(x) == 0:
        return np.array([]), {}
    edges = np.arange(0.0, x.max() + bin_width, bin_width)
    centres, stats = [], {q: [] for q in (10, 25, 50, 75, 90)}
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (x >= lo) & (x < hi)
        if not np.any(sel):
            continue
        centres.append(0.5 * (lo + hi))
        for q in stats:
            stats[q].append(np.percentile(y[sel], q))
    return np.array(centres), {q: np.array(v) for q, v in stats.items()}


def figure_args(doc, add_options=None, argv=None):
    """The command line every plot takes: the data CSV, the output PNG and --title, plus the
    script's own options (`add_options(parser)`); a wrong command line exits 2 with `doc`.
    `argv` None: sys.argv (a script run alone); plot_report.py passes each figure's own."""
    parser = argparse.ArgumentParser(usage=doc)
    parser.add_argument("data")
    parser.add_argument("out")
    parser.add_argument("--title", default="")
    if add_options is not None:
        add_options(parser)
    return parser.parse_args(argv)


def load_or_placeholder(args, key, text):
    """The data CSV's columns, or None after writing a placeholder PNG saying `text` when its
    column `key` is empty (nothing to draw)."""
    data = read_csv(args.data)
    if not data.get(key):
        empty_figure(args.out, text)
        return None
    return data


def grid_and_legend(axes, **legend):
    """The report's axis style: a thin grid and a small legend on every axis."""
    for ax in axes:
        ax.grid(True, linewidth=0.3)
        ax.legend(fontsize=8, **legend)


# colours of the fault windows on every time axis, by fault type (others purple)
FAULT_COLOURS = {"encoder_read_failure": "tab:red", "slip": "tab:orange"}


def fault_windows(path, t_end):
    """[(index, type, start, stop)] from an events.csv (fault_start / fault_stop of
    faults[index]); a window still open at the end stops at t_end. [] without the file."""
    if not path or not os.path.exists(path):
        return []
    open_windows, windows = {}, []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            match = re.match(r"faults\[(\d+)\] (\S+)", row.get("detail") or "")
            if not match:
                continue
            key, kind = match.group(1), match.group(2)
            if row["type"] == "fault_start":
                open_windows[key] = (kind, float(row["t_s"]))
            elif row["type"] == "fault_stop" and key in open_windows:
                kind, start = open_windows.pop(key)
                windows.append((int(key), kind, start, float(row["t_s"])))
    windows += [(int(key), kind, start, t_end) for key, (kind, start) in open_windows.items()]
    return sorted(windows)


def spans(t, flags):
    """[(start, stop)] of the runs of true values of `flags` over the times `t`."""
    out, start = [], None
    for time, flag in zip(t, flags):
        if flag and start is None:
            start = time
        elif not flag and start is not None:
            out.append((start, time))
            start = None
    if start is not None:
        out.append((start, t[-1]))
    return out


def shade_windows(ax, windows, slip=(), label=True):
    """Shades the fault windows (by type) and the spans of true slip (grey hatching) on a time
    axis; labels each kind once when `label`. One collection per kind: a run has tens of spans
    on each of its axes, and a patch each was a fifth of its timeline's drawing."""
    by_kind = {}
    for _, kind, start, stop in windows:
        by_kind.setdefault(kind, []).append((start, stop - start))
    band = ax.get_xaxis_transform()  # x in data, y over the whole axis height
    for kind, ranges in by_kind.items():
        ax.broken_barh(ranges, (0, 1), transform=band, color=FAULT_COLOURS.get(kind, "tab:purple"),
                       alpha=0.15, lw=0, label=f"{kind} window" if label else None)
    if slip:
        ax.broken_barh([(start, stop - start) for start, stop in slip], (0, 1), transform=band,
                       facecolor="none", edgecolor="0.45", hatch="////", lw=0,
                       label="true slip" if label else None)


def draw_key(ax, x=1.01, y=1.0, fontsize=7):
    """The labelled artists of `ax` as a key from (x, y) in axes coordinates down, beside the
    axes: a sample of each (its line, marker or patch in its own style) and its label, a line
    each. What ax.legend draws without its frame, for the figures drawn for every run:
    matplotlib's legend lays its entries out through nested boxes that measure each label five
    times, a fifth of a run's timeline. Call it once the axes have their final place (after
    subplots_adjust)."""
    fig = ax.figure
    step = 1.4 * fontsize  # points from one entry to the next
    axes_height = ax.get_position().height * fig.get_figheight() * 72.0  # points
    box_height = 0.7 * fontsize / axes_height  # a patch sample's height, in axes heights
    for i, (handle, label) in enumerate(zip(*ax.get_legend_handles_labels())):
        at = mtransforms.offset_copy(ax.transAxes, fig, y=-(i + 0.5) * step, units="points")
        if isinstance(handle, Line2D):
            marks_only = handle.get_linestyle() in ("None", "", " ", "none")
            xs = [x + 0.0125] if marks_only else [x, x + 0.025]
            ax.add_line(Line2D(xs, [y] * len(xs), transform=at, clip_on=False,
                               color=handle.get_color(), linestyle=handle.get_linestyle(),
                               linewidth=handle.get_linewidth(), marker=handle.get_marker(),
                               markersize=handle.get_markersize(),
                               markeredgewidth=handle.get_markeredgewidth(),
                               fillstyle=handle.get_fillstyle(), alpha=handle.get_alpha()))
        elif isinstance(handle, LineCollection):
            ax.add_line(Line2D([x, x + 0.025], [y, y], transform=at, clip_on=False,
                               color=handle.get_colors()[0], linewidth=handle.get_linewidths()[0]))
        else:  # a collection of patches: the fault windows and slip spans
            face, edge = handle.get_facecolor(), handle.get_edgecolor()
            ax.add_patch(Rectangle((x, y - box_height / 2), 0.025, box_height, transform=at,
                                   clip_on=False, facecolor=face[0] if len(face) else "none",
                                   edgecolor=edge[0] if len(edge) else "none",
                                   hatch=handle.get_hatch(), linewidth=0))
        ax.text(x + 0.032, y, label, transform=at, fontsize=fontsize, va="center", ha="left")


def clipped_limits(values, floor=1.0):
    """Axis limits from the 5th-95th percentiles of `values` (at least +-floor) with a margin,
    so a few degenerate values do not flatten the rest; those beyond are drawn at the edge."""
    values = values[np.isfinite(values)]
    if not len(values):
        return -floor, floor
    lo, hi = np.percentile(values, [5, 95])
    lo, hi = min(lo, -floor), max(hi, floor)
    pad = 0.15 * (hi - lo)
    return lo - pad, hi + pad


_REUSED = {}


def reused_subplots(rows, cols, **kwargs):
    """plt.subplots for a figure drawn once per run: the first call makes it, later calls (in the
    same process, same layout) hand back the same figure with its axes emptied - lines,
    collections, patches, texts and legends removed, autoscaling on again. Making the axes and
    their ticks is about half of such a figure's time, and a campaign draws it for every run.
    Release it with plt.close only at exit; savefig as usual."""
    key = (rows, cols, tuple(sorted((k, repr(v)) for k, v in kwargs.items())))
    if key not in _REUSED:
        _REUSED[key] = plt.subplots(rows, cols, **kwargs)
        return _REUSED[key]
    fig, axes = _REUSED[key]
    for ax in fig.axes:
        for artist in list(ax.lines) + list(ax.collections) + list(ax.patches) + list(ax.texts):
            artist.remove()
        if ax.get_legend() is not None:
            ax.get_legend().remove()
        ax.set_title("")
        ax.set_prop_cycle(None)  # the colours start over, as on a new axis
        ax.relim()
        ax.set_autoscale_on(True)
    return fig, axes
