"""Shared helpers of the report plots (scripts/plot_*.py), run by `tacsim report`.

Each plot script reads one CSV written by the C++ report (plots/data/*.csv) and writes one PNG.
The numbers come from the C++ metrics; these scripts only draw. Debian's python3-matplotlib and
python3-numpy are enough.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)
import numpy as np  # noqa: E402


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


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)


def empty_figure(path, text):
    """A placeholder PNG when there is nothing to draw, so the report always has its figures."""
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.text(0.5, 0.5, text, ha="center", va="center")
    ax.set_axis_off()
    save(fig, path)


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


def figure_args(doc, add_options=None):
    """The command line every plot takes: the data CSV, the output PNG and --title, plus the
    script's own options (`add_options(parser)`); a wrong command line exits 2 with `doc`."""
    parser = argparse.ArgumentParser(usage=doc)
    parser.add_argument("data")
    parser.add_argument("out")
    parser.add_argument("--title", default="")
    if add_options is not None:
        add_options(parser)
    return parser.parse_args()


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
