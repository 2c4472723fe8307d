#!/usr/bin/env python3
"""Paper Fig. 7: wall-plane paths per group (path shape: line, sine). Stations every 0.1 m of the
nominal (commanded) path's arc length, so a station is the same point of the path in every run.
Black: the mean ground-truth TCP over the runs at each station; red (25-75 %) and green (10-90 %)
ellipses hold the odometry estimates there (semi-axes = half the percentile ranges in x and z,
centred on the range midpoints); blue cross: the median estimate. Ellipses, medians and the mean
truth only where at least MIN_RUNS runs reach the station (plot_common.py); the thin axis below
each panel counts them. Runs whose contact phase failed or whose true path length is an outlier
(plot_common.set_apart) are drawn apart as thin grey estimated paths, named in the legend.

usage: plot_fig7_wall_paths.py fig7_stations.csv out.png
"""
import sys

import numpy as np
from matplotlib.patches import Ellipse

from plot_common import (MIN_RUNS, apart_label, count_axis, figure_args, floats,
                         load_or_placeholder, plt, read_runs, save, set_apart)


def main(argv=None):
    args = figure_args(__doc__, argv=argv)
    data = load_or_placeholder(args, "group", "no contact phase")
    if data is None:
        return 0
    group = np.array(data["group"])
    run = np.array(data["run"])
    station = floats(data["station_m"])
    tx, tz = floats(data["true_x_m"]), floats(data["true_z_m"])
    ex, ez = floats(data["est_x_m"]), floats(data["est_z_m"])
    has_des = "des_x_m" in data
    dx = floats(data["des_x_m"]) if has_des else None
    dz = floats(data["des_z_m"]) if has_des else None
    apart = set_apart(read_runs(args.data))
    names = list(dict.fromkeys(group))
    fig, axes = plt.subplots(2, len(names), figsize=(6 * len(names), 6.2), squeeze=False,
                             gridspec_kw={"height_ratios": [5, 1]})
    for column, name in enumerate(names):
        ax, ax_count = axes[0][column], axes[1][column]
        in_group = group == name
        group_runs = list(dict.fromkeys(run[in_group]))
        pooled = [r for r in group_runs if r not in apart]
        kept = in_group & np.isin(run, pooled)
        stations = sorted(set(station[in_group]))
        counts, mean_x, mean_z, drawn = [], [], [], 0
        for s in stations:
            sel = kept & (station == s)
            n = int(np.sum(sel))
            counts.append(n)
            if n < MIN_RUNS:
                mean_x.append(np.nan)
                mean_z.append(np.nan)
                continue
            drawn += 1
            mean_x.append(tx[sel].mean())
            mean_z.append(tz[sel].mean())
            for lo, hi, colour in ((10, 90, "tab:green"), (25, 75, "tab:red")):
                x_lo, x_hi = np.percentile(ex[sel], [lo, hi])
                z_lo, z_hi = np.percentile(ez[sel], [lo, hi])
                ax.add_patch(
                    Ellipse(
                        (0.5 * (x_lo + x_hi), 0.5 * (z_lo + z_hi)),
                        max(x_hi - x_lo, 1e-4),
                        max(z_hi - z_lo, 1e-4),
                        facecolor=colour,
                        edgecolor=colour,
                        alpha=0.35,
                    )
                )
            ax.plot(np.median(ex[sel]), np.median(ez[sel]), "b+", markersize=8)
        if has_des and group_runs:
            first = in_group & (run == group_runs[0])
            ax.plot(dx[first], dz[first], "--", color="tab:orange", linewidth=1.0,
                    label="commanded path")
        # the runs of the group that reach too few stations to be pooled are drawn one by one
        for r in pooled:
            sel = in_group & (run == r)
            beyond = np.array([counts[stations.index(s)] < MIN_RUNS for s in station[sel]])
            if np.any(beyond):
                ax.plot(ex[sel][beyond], ez[sel][beyond], ".", color="tab:blue", markersize=2)
                ax.plot(tx[sel][beyond], tz[sel][beyond], ".", color="k", markersize=1.5)
        for r in apart:
            sel = in_group & (run == r)
            if np.any(sel):
                ax.plot(ex[sel], ez[sel], "-", color="0.55", linewidth=0.8)
                ax.plot(tx[sel], tz[sel], ":", color="0.55", linewidth=0.8)
        if drawn:
            ax.plot(mean_x, mean_z, "k-", linewidth=1.5, label="ground truth (mean of the pooled runs)")
        if drawn:
            ax.plot([], [], "b+", label="median estimate")
            ax.add_patch(Ellipse((0, 0), 0, 0, color="tab:red", alpha=0.35, label="25-75 %"))
            ax.add_patch(Ellipse((0, 0), 0, 0, color="tab:green", alpha=0.35, label="10-90 %"))
        if any(np.array(counts) < MIN_RUNS):
            ax.plot([], [], ".", color="tab:blue", label=f"single runs at stations of < {MIN_RUNS} runs (estimate blue, truth black)")
        in_this = [r for r in apart if r in group_runs]
        if in_this:
            ax.plot([], [], "-", color="0.55", linewidth=0.8,
                    label=apart_label({r: apart[r] for r in in_this}) + " (est. solid, true dotted)")
        ax.set_title(f"{name}: {len(pooled)} runs pooled of {len(group_runs)}, "
                     f"{drawn} of {len(stations)} stations", fontsize=10)
        ax.set_xlabel("x_S [m] (left seen from the UAV)")
        ax.set_ylabel("z_S [m]")
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, linewidth=0.3)
        ax.legend(fontsize=7, loc="upper right")  # "best" tries every point: slow
        count_axis(ax_count, np.array(stations), np.array(counts), len(pooled),
                   xlabel="station: nominal arc length [m]")
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
