#!/usr/bin/env python3
"""The map of a sweep (`tacsim sweep`, `tacsim report SWEEP_DIR`): one metric of sweep.csv over
the axes. One axis: the point means with +-1 std error bars. Two axes on a grid: a heat map.
More axes on a grid: small multiples, one heat map of the first two axes per combination of the
others. A random or Latin-hypercube design: a scatter of the first two axes coloured by the
metric. Points where a run failed or a mission did not complete are marked as such (hatched
cells / red rings, with the outcome written in), never shown as a plain low number.

usage: plot_sweep.py sweep.csv out.png --metric coverage_pct --axes KEY [KEY ...]
                     [--design grid] [--title NAME]
"""
import sys
from collections import Counter

import numpy as np

from plot_common import figure_args, plt, read_csv, save

OUTCOMES = ["approach_timeout", "align_timeout", "recovery_failed", "duration_elapsed",
            "sim_failed", "failed", "missing"]
SHORT = {"approach_timeout": "no contact", "align_timeout": "no align",
         "recovery_failed": "lost contact", "duration_elapsed": "out of time",
         "sim_failed": "sim failed", "failed": "run failed", "missing": "not run"}


def options(parser):
    parser.add_argument("--metric", default="coverage_pct")
    parser.add_argument("--axes", nargs="+", required=True)
    parser.add_argument("--design", default="grid")


def number(text):
    try:
        return float(text)
    except ValueError:
        return float("nan")


def axis_values(texts):
    """Sorted unique values of an axis column and whether they are all numbers."""
    unique = list(dict.fromkeys(texts))
    numeric = all(np.isfinite(number(t)) for t in unique)
    if numeric:
        unique.sort(key=number)
    return unique, numeric


class Points:
    """The rows of sweep.csv with what a figure needs."""

    def __init__(self, data, metric, axes):
        self.n = len(data["point"])
        self.axes = {a: data[a] for a in axes}
        column = metric if metric == "completed_pct" else metric + "_mean"
        self.mean = np.array([number(v) if v else np.nan for v in data[column]])
        spread = data.get(metric + "_std", [""] * self.n)
        self.std = np.array([number(v) if v else 0.0 for v in spread])
        runs = [int(v) for v in data["runs"]]
        completed = [int(v) for v in data["completed"]]
        self.incomplete = [c < r for c, r in zip(completed, runs)]
        self.note = []
        for i in range(self.n):
            if not self.incomplete[i]:
                self.note.append("")
                continue
            counts = Counter({o: int(data[o][i]) for o in OUTCOMES if o in data and data[o][i]})
            worst = counts.most_common(1)[0][0] if counts and max(counts.values()) > 0 else "?"
            label = SHORT.get(worst, worst)
            failure = data.get("failure", [""] * self.n)[i]
            if worst == "failed" and failure:
                # the simulator's reason, e.g. "crashed into the wall" -> "crashed"
                label = failure.split(" into ")[0][:18]
            self.note.append(f"{label}\n{completed[i]}/{runs[i]} done")


# a map with more cells than this along an axis is dense: no numbers in its cells (the
# incomplete ones keep their hatch and red outline) and at most MAX_TICKS tick labels per axis
MAX_LABELLED_CELLS = 12
MAX_TICKS = 11


def thinned_ticks(values):
    """Every k-th tick position and label, so that at most MAX_TICKS are drawn."""
    step = max(1, -(-len(values) // MAX_TICKS))
    positions = list(range(0, len(values), step))
    return positions, [values[k] for k in positions]


def heat_map(ax, points, rows, x_key, y_key, vmin, vmax, metric):
    """One heat map of `rows` (indices into points) over x_key x y_key; returns the image."""
    xs, _ = axis_values([points.axes[x_key][i] for i in rows])
    ys, _ = axis_values([points.axes[y_key][i] for i in rows])
    grid = np.full((len(ys), len(xs)), np.nan)
    cell = {}
    for i in rows:
        c = xs.index(points.axes[x_key][i])
        r = ys.index(points.axes[y_key][i])
        grid[r, c] = points.mean[i]
        cell[(r, c)] = i
    image = ax.imshow(np.ma.masked_invalid(grid), origin="lower", cmap="viridis", vmin=vmin,
                      vmax=vmax, aspect="auto")
    ax.set_facecolor("0.85")  # no value at all (every run failed): grey
    dense = len(xs) > MAX_LABELLED_CELLS or len(ys) > MAX_LABELLED_CELLS
    for (r, c), i in cell.items():
        value = points.mean[i]
        text = "-" if not np.isfinite(value) else f"{value:.3g}"
        if points.incomplete[i]:
            # hatched and outlined in red, with the outcome: a failure, not a low number
            ax.add_patch(plt.Rectangle((c - 0.5, r - 0.5), 1, 1, fill=False, hatch="///",
                                       edgecolor="tab:red", linewidth=1.5))
            text += "\n" + points.note[i]
        if dense:
            continue
        bright = np.isfinite(value) and vmax > vmin and (value - vmin) / (vmax - vmin) > 0.6
        ax.text(c, r, text, ha="center", va="center", fontsize=7,
                color="black" if bright or not np.isfinite(value) else "white")
    ax.set_xticks(*thinned_ticks(xs))
    ax.set_yticks(*thinned_ticks(ys))
    ax.set_xlabel(x_key)
    ax.set_ylabel(y_key)
    return image


def line_plot(points, key, metric, title, out):
    xs, numeric = axis_values(points.axes[key])
    order = sorted(range(points.n), key=lambda i: xs.index(points.axes[key][i]))
    x = np.array([number(points.axes[key][i]) if numeric else xs.index(points.axes[key][i])
                  for i in order])
    y, e = points.mean[order], points.std[order]
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.errorbar(x, y, yerr=e, fmt="o-", capsize=3, color="tab:blue", label=f"{metric} (mean ± std)")
    bad = [k for k, i in enumerate(order) if points.incomplete[i]]
    if bad:
        ax.scatter(x[bad], np.nan_to_num(y[bad]), s=160, facecolors="none", edgecolors="tab:red",
                   linewidths=2, label="mission not completed / failed", zorder=3)
        for k in bad:
            ax.annotate(points.note[order[k]], (x[k], np.nan_to_num(y[k])), fontsize=7,
                        color="tab:red", xytext=(6, 6), textcoords="offset points")
    if not numeric:
        ax.set_xticks(range(len(xs)), xs)
    ax.set_xlabel(key)
    ax.set_ylabel(metric)
    ax.set_title(title)
    ax.grid(True, linewidth=0.3)
    ax.legend(fontsize=8)
    save(fig, out)


def scatter(points, keys, metric, title, out, vmin, vmax):
    x = np.array([number(v) for v in points.axes[keys[0]]])
    y = (np.array([number(v) for v in points.axes[keys[1]]]) if len(keys) > 1
         else np.zeros(points.n))
    fig, ax = plt.subplots(figsize=(6.5, 5))
    good = np.array([not b for b in points.incomplete])
    sc = ax.scatter(x[good], y[good], c=points.mean[good], cmap="viridis", s=50, vmin=vmin,
                    vmax=vmax)
    if (~good).any():
        ax.scatter(x[~good], y[~good], marker="x", color="tab:red", s=60,
                   label="mission not completed / failed")
        ax.legend(fontsize=8)
    fig.colorbar(sc, ax=ax, label=metric)
    ax.set_xlabel(keys[0])
    ax.set_ylabel(keys[1] if len(keys) > 1 else "")
    ax.set_title(title)
    ax.grid(True, linewidth=0.3)
    save(fig, out)


def main(argv=None):
    args = figure_args(__doc__, options, argv)
    data = read_csv(args.data)
    points = Points(data, args.metric, args.axes)
    title = f"{args.title}: {args.metric}" if args.title else args.metric
    finite = points.mean[np.isfinite(points.mean)]
    vmin, vmax = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    if args.metric in ("coverage_pct", "completed_pct"):
        vmin, vmax = 0.0, 100.0  # a share: the full scale, so 93 % does not look like a failure
    if vmax == vmin:
        vmin, vmax = vmin - 1.0, vmax + 1.0
    if len(args.axes) == 1:
        line_plot(points, args.axes[0], args.metric, title, args.out)
        return 0
    if args.design != "grid":
        scatter(points, args.axes, args.metric, title, args.out, vmin, vmax)
        return 0
    x_key, y_key = args.axes[1], args.axes[0]
    facet_keys = args.axes[2:]
    facets = list(dict.fromkeys(
        tuple(points.axes[k][i] for k in facet_keys) for i in range(points.n)))
    cols = min(len(facets), 3)
    rows = (len(facets) + cols - 1) // cols
    fig, axs = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.2 * rows), squeeze=False)
    image = None
    for f, facet in enumerate(facets):
        ax = axs[f // cols][f % cols]
        members = [i for i in range(points.n)
                   if tuple(points.axes[k][i] for k in facet_keys) == facet]
        image = heat_map(ax, points, members, x_key, y_key, vmin, vmax, args.metric)
        if facet_keys:
            ax.set_title(", ".join(f"{k}={v}" for k, v in zip(facet_keys, facet)), fontsize=9)
    for f in range(len(facets), rows * cols):
        axs[f // cols][f % cols].set_axis_off()
    fig.colorbar(image, ax=axs, label=args.metric, shrink=0.8)
    fig.suptitle(title + "  (hatched: a run failed or a mission did not complete)", fontsize=10)
    fig.savefig(args.out, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
