#!/usr/bin/env python3
"""Paper Fig. 9: yaw of the UAV gamma_WB and of the wall gamma_WS (motion capture) and the
revolute joint theta over time for one run, with t_c, the alignment time and the theta band.
Marked on both time axes: the fault windows of the run (events.csv fault_start/fault_stop: one
bar per fault along the top of the axis, coloured by type, so a whole-flight window does not hide
the others) and every failed rotary read (the encoder_read_failed column: red crosses on
theta, red ticks along the bottom of the yaw axis), so the theta spikes they cause read as such.

usage: plot_fig9_yaw.py fig9_yaw.csv out.png [--title T] [--t-contact S] [--t-aligned S]
                        [--band-deg D] [--events events.csv]
"""
import sys

import numpy as np

from plot_common import (FAULT_COLOURS, fault_windows, figure_args, floats, grid_and_legend,
                         load_or_placeholder, plt, save)


def add_options(parser):
    parser.add_argument("--t-contact", type=float, default=None)
    parser.add_argument("--t-aligned", type=float, default=None)
    parser.add_argument("--band-deg", type=float, default=None)
    parser.add_argument("--events", default=None)


def main(argv=None):
    args = figure_args(__doc__, add_options, argv)
    data = load_or_placeholder(args, "t_s", "no data")
    if data is None:
        return 0
    t = floats(data["t_s"])
    theta = floats(data["theta_deg"])
    failed = np.array([v == "1" for v in data.get("encoder_read_failed", ["0"] * len(t))])
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    ax1.plot(t, floats(data["yaw_WB_deg"]), label="UAV yaw gamma_WB")
    ax1.plot(t, floats(data["yaw_WS_deg"]), "--", label="wall yaw gamma_WS")
    ax1.set_ylabel("yaw [deg]")
    ax2.plot(t, theta, color="tab:green", label="revolute joint theta")
    if np.any(failed):
        ax2.plot(t[failed], theta[failed], "x", color="r", markersize=5,
                 label=f"failed encoder read ({int(np.sum(failed))})")
        ax1.plot(t[failed], np.zeros(int(np.sum(failed))), "|", color="r", markersize=8,
                 transform=ax1.get_xaxis_transform(), label="failed encoder read")
    if args.band_deg is not None:
        for sign in (1, -1):
            ax2.axhline(sign * args.band_deg, color="r", linestyle=":", linewidth=0.8)
    ax2.set_ylabel("theta [deg]")
    ax2.set_xlabel("t [s]")
    windows = [w for w in fault_windows(args.events, t[-1]) if w[3] >= t[0] and w[2] <= t[-1]]
    rows = sorted({w[0] for w in windows})
    for ax in (ax1, ax2):
        if rows:  # room above the data for the bars
            lo, hi = ax.get_ylim()
            ax.set_ylim(lo, hi + (hi - lo) * 0.035 * (len(rows) + 1) / (1 - 0.035 * (len(rows) + 1)))
        labelled = set()
        for index, kind, start, stop in windows:
            colour = FAULT_COLOURS.get(kind, "tab:purple")
            y = 0.985 - 0.03 * rows.index(index)
            ax.plot([max(start, t[0]), min(stop, t[-1])], [y, y], "-", color=colour, linewidth=3,
                    alpha=0.7, solid_capstyle="butt", transform=ax.get_xaxis_transform(),
                    label=None if kind in labelled else f"{kind} window (bars)")
            labelled.add(kind)
        for value, label, style in ((args.t_contact, "t_c", "k:"), (args.t_aligned, "aligned", "m:")):
            if value is not None:
                ax.axvline(value, color=style[0], linestyle=":", linewidth=1.0, label=label)
        ax.set_xlim(t[0], t[-1])
    ax2.plot([], [], "r:", linewidth=0.8, label="theta band")
    grid_and_legend((ax1, ax2), loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax1.set_title(f"alignment: {args.title}")
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
