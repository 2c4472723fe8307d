#!/usr/bin/env python3
"""Paper Fig. 9: yaw of the UAV gamma_WB and of the wall gamma_WS (motion capture) and the
revolute joint theta over time for one run, with t_c, the alignment time and the theta band.

usage: plot_fig9_yaw.py fig9_yaw.csv out.png [--title T] [--t-contact S] [--t-aligned S]
                        [--band-deg D]
"""
import sys

from plot_common import figure_args, floats, grid_and_legend, load_or_placeholder, plt, save


def add_options(parser):
    parser.add_argument("--t-contact", type=float, default=None)
    parser.add_argument("--t-aligned", type=float, default=None)
    parser.add_argument("--band-deg", type=float, default=None)


def main():
    args = figure_args(__doc__, add_options)
    data = load_or_placeholder(args, "t_s", "no data")
    if data is None:
        return 0
    t = floats(data["t_s"])
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax1.plot(t, floats(data["yaw_WB_deg"]), label="UAV yaw gamma_WB")
    ax1.plot(t, floats(data["yaw_WS_deg"]), "--", label="wall yaw gamma_WS")
    ax1.set_ylabel("yaw [deg]")
    ax2.plot(t, floats(data["theta_deg"]), color="tab:green", label="revolute joint theta")
    if args.band_deg is not None:
        for sign in (1, -1):
            ax2.axhline(sign * args.band_deg, color="r", linestyle=":", linewidth=0.8)
    ax2.set_ylabel("theta [deg]")
    ax2.set_xlabel("t [s]")
    for ax in (ax1, ax2):
        for value, label, style in ((args.t_contact, "t_c", "k:"), (args.t_aligned, "aligned", "m:")):
            if value is not None:
                ax.axvline(value, color=style[0], linestyle=":", linewidth=1.0, label=label)
    grid_and_legend((ax1, ax2))
    ax1.set_title(f"alignment: {args.title}")
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
