#!/usr/bin/env python3
"""Paper Fig. 10: top view (world x-y) of the true and estimated UAV body positions during wall
following; grey dotted lines join points of equal time (every ~3 s), circles mark the start,
crosses the end; the wall is the line through the TCP at t_c along the wall frame's x axis.

usage: plot_fig10_top_view.py fig10_top_view.csv out.png [--title T] [--wall-x X] [--wall-y Y]
                              [--wall-yaw-deg D] [--every-s 3]
"""
import sys

import numpy as np

from plot_common import figure_args, floats, grid_and_legend, load_or_placeholder, plt, save


def add_options(parser):
    parser.add_argument("--wall-x", type=float, default=None)
    parser.add_argument("--wall-y", type=float, default=None)
    parser.add_argument("--wall-yaw-deg", type=float, default=None)
    parser.add_argument("--every-s", type=float, default=3.0)


def main(argv=None):
    args = figure_args(__doc__, add_options, argv)
    data = load_or_placeholder(args, "t_s", "no contact phase")
    if data is None:
        return 0
    t = floats(data["t_s"])
    tx, ty = floats(data["true_x_m"]), floats(data["true_y_m"])
    ex, ey = floats(data["est_x_m"]), floats(data["est_y_m"])
    fig, ax = plt.subplots(figsize=(8, 5))
    next_t = t[0]
    for i in range(len(t)):
        if t[i] >= next_t:
            ax.plot([tx[i], ex[i]], [ty[i], ey[i]], ":", color="0.6", linewidth=0.8)
            next_t += args.every_s
    ax.plot(tx, ty, "k-", label="true (mocap)")
    ax.plot(ex, ey, "b-", label="estimated")
    for x, y, colour in ((tx, ty, "k"), (ex, ey, "b")):
        ax.plot(x[0], y[0], "o", color=colour, fillstyle="none")
        ax.plot(x[-1], y[-1], "x", color=colour)
    if None not in (args.wall_x, args.wall_y, args.wall_yaw_deg):
        direction = np.array([np.cos(np.radians(args.wall_yaw_deg)), np.sin(np.radians(args.wall_yaw_deg))])
        # the stretch of the wall the flight covers (the body's path projected on it), +-0.2 m
        along = (tx - args.wall_x) * direction[0] + (ty - args.wall_y) * direction[1]
        ends = np.array([args.wall_x, args.wall_y]) + np.outer(
            [min(along.min(), 0.0) - 0.2, max(along.max(), 0.0) + 0.2], direction)
        ax.plot(ends[:, 0], ends[:, 1], color="tab:brown", linewidth=3, alpha=0.6, label="wall")
    ax.set_xlabel("x_W [m]")
    ax.set_ylabel("y_W [m]")
    ax.set_aspect("equal", adjustable="datalim")
    grid_and_legend((ax,))
    ax.set_title(f"top view: {args.title}")
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
