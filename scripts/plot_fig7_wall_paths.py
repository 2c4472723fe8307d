#!/usr/bin/env python3
"""Paper Fig. 7: wall-plane paths per group (trajectory type). Black: the mean ground-truth path
over the runs; at each station (every 0.1 m of true arc length) the red (25-75 %) and green
(10-90 %) ellipses hold the odometry estimates (semi-axes = half the percentile ranges in x and z,
centred on the range midpoints); blue cross: the median estimate.

usage: plot_fig7_wall_paths.py fig7_stations.csv out.png
"""
import sys

import numpy as np
from matplotlib.patches import Ellipse

from plot_common import figure_args, floats, grid_and_legend, load_or_placeholder, plt, save


def main():
    args = figure_args(__doc__)
    data = load_or_placeholder(args, "group", "no contact phase")
    if data is None:
        return 0
    group = np.array(data["group"])
    station = floats(data["station_m"])
    tx, tz = floats(data["true_x_m"]), floats(data["true_z_m"])
    ex, ez = floats(data["est_x_m"]), floats(data["est_z_m"])
    names = list(dict.fromkeys(group))
    fig, axes = plt.subplots(1, len(names), figsize=(6 * len(names), 5), squeeze=False)
    for ax, name in zip(axes[0], names):
        in_group = group == name
        runs = len(set(np.array(data["run"])[in_group]))
        mean_x, mean_z = [], []
        for s in sorted(set(station[in_group])):
            sel = in_group & (station == s)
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
        ax.plot(mean_x, mean_z, "k-", linewidth=1.5, label="ground truth (mean)")
        ax.plot([], [], "b+", label="median estimate")
        ax.add_patch(Ellipse((0, 0), 0, 0, color="tab:red", alpha=0.35, label="25-75 %"))
        ax.add_patch(Ellipse((0, 0), 0, 0, color="tab:green", alpha=0.35, label="10-90 %"))
        ax.set_title(f"{name} ({runs} runs)")
        ax.set_xlabel("x_S [m] (left seen from the UAV)")
        ax.set_ylabel("z_S [m]")
        ax.set_aspect("equal", adjustable="datalim")
    grid_and_legend(axes[0])
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
