#!/usr/bin/env python3
"""Paper Fig. 8: Cartesian error of the UAV body position in the wall frame, per component,
against the true distance travelled: median (line), 25-75 % and 10-90 % bands over all runs.

usage: plot_fig8_body_error.py fig8_body_error.csv out.png
"""
import sys

from plot_common import figure_args, floats, load_or_placeholder, percentile_bands, plt, save


def main():
    args = figure_args(__doc__)
    data = load_or_placeholder(args, "run", "no contact phase")
    if data is None:
        return 0
    s = floats(data["s_m"])
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, key, label in zip(axes, ("ex_m", "ey_m", "ez_m"), ("x", "y", "z")):
        centres, q = percentile_bands(s, floats(data[key]), 0.05)
        if len(centres):
            ax.fill_between(centres, q[10], q[90], color="tab:blue", alpha=0.2, label="10-90 %")
            ax.fill_between(centres, q[25], q[75], color="tab:blue", alpha=0.4, label="25-75 %")
            ax.plot(centres, q[50], "k-", label="median")
        ax.axhline(0.0, color="k", linewidth=0.5)
        ax.set_ylabel(f"e_{label} [m]")
        ax.grid(True, linewidth=0.3)
    axes[0].legend(fontsize=8, loc="upper left")
    axes[0].set_title(f"body error p_SB,est - p_SB,true ({len(set(data['run']))} runs)")
    axes[-1].set_xlabel("true distance travelled on the wall [m]")
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
