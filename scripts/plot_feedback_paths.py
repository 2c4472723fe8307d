#!/usr/bin/env python3
"""Contact-based flight: wall-plane paths over the rows that fly the path, one panel per run (the first
--runs of them): the commanded path point p_SO_des (dashed), the true TCP (blue, in the true wall
frame with its origin at the true TCP at t_c) and the odometry's estimate p_SO (red), titled with
the feedback the controller flew on (mocap or tactile). A report over the mocap-fed and the
tactile-fed runs of one scenario shows both side by side.

usage: plot_feedback_paths.py feedback_paths.csv out.png [--runs N] [--title T]
"""
import sys

from plot_common import figure_args, floats, load_or_placeholder, plt, save


def main(argv=None):
    args = figure_args(__doc__, lambda p: p.add_argument("--runs", type=int, default=4), argv)
    data = load_or_placeholder(args, "run", "no path flown")
    if data is None:
        return 0
    runs = list(dict.fromkeys(data["run"]))[: max(1, args.runs)]
    columns = min(2, len(runs))
    rows = (len(runs) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(6 * columns, 4.5 * rows), squeeze=False)
    for ax in axes.flat[len(runs):]:
        ax.set_axis_off()
    for ax, run in zip(axes.flat, runs):
        sel = [i for i, r in enumerate(data["run"]) if r == run]
        column = lambda name: floats([data[name][i] for i in sel])  # noqa: E731
        ax.plot(column("des_x_m"), column("des_z_m"), "k--", lw=1.2, label="commanded p_SO_des")
        ax.plot(column("true_x_m"), column("true_z_m"), "tab:blue", lw=1.5, label="true TCP")
        ax.plot(column("est_x_m"), column("est_z_m"), "tab:red", lw=1.0, label="odometry p_SO")
        ax.set_title(f"{run}: feedback {data['feedback'][sel[0]]}", fontsize=10)
        ax.set_xlabel("x_S [m]")
        ax.set_ylabel("z_S [m]")
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, linewidth=0.3)
        ax.legend(fontsize=8, loc="upper right")  # "best" tries every point: slow
    if args.title:
        fig.suptitle(args.title)
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
