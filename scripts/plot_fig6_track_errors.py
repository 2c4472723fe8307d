#!/usr/bin/env python3
"""Paper Fig. 6: on-track and off-track error vs segment length, box plots, raw (grey),
calibrated over all segments (blue) and calibrated over the functional-window segments (green,
the fit on those segments), in metres (signed) with the +-5 % l (on-track) and +-2.5 % l
(off-track) lines.

usage: plot_fig6_track_errors.py fig6_segments.csv out.png
"""
import sys

import numpy as np

from plot_common import figure_args, floats, load_or_placeholder, plt, save


def main():
    args = figure_args(__doc__)
    data = load_or_placeholder(args, "variant", "no segments")
    if data is None:
        return 0
    variant = np.array(data["variant"])
    length = floats(data["length_m"])
    on = floats(data["on_track_m"])
    off = floats(data["off_track_m"])
    defined = np.array([v == "1" for v in data["angle_defined"]])
    functional = np.array([v == "1" for v in data.get("functional", ["1"] * len(length))])
    lengths = sorted(set(length))
    positions = np.arange(len(lengths))
    fig, axes = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for ax, values, band, title in (
        (axes[0], on, 0.05, "on-track error L_true - L_odom"),
        (axes[1], off, 0.025, "off-track error tan(angle) |chord|"),
    ):
        for offset, name, colour, label in (
            (-0.26, "raw", "0.6", "raw"),
            (0.0, "calibrated", "tab:blue", "calibrated"),
            (0.26, "calibrated_functional", "tab:green", "calibrated, functional windows"),
        ):
            groups = []
            for l in lengths:
                sel = (variant == name) & (length == l)
                if name == "calibrated_functional":
                    sel &= functional
                if values is off:
                    sel &= defined
                groups.append(values[sel])
            if not any(len(g) for g in groups):
                continue
            box = ax.boxplot(
                [g if len(g) else [np.nan] for g in groups],
                positions=positions + offset,
                widths=0.22,
                whis=1.5,
                patch_artist=True,
                flierprops={"marker": ".", "markersize": 3, "markeredgecolor": colour},
            )
            for patch in box["boxes"]:
                patch.set_facecolor(colour)
                patch.set_alpha(0.6)
            ax.plot([], [], color=colour, linewidth=6, alpha=0.6, label=label)
        for i, l in enumerate(lengths):
            for sign in (1, -1):
                ax.plot([i - 0.45, i + 0.45], [sign * band * l] * 2, "r--", linewidth=0.8)
        ax.plot([], [], "r--", linewidth=0.8, label=f"+-{band * 100:g} % of l")
        ax.axhline(0.0, color="k", linewidth=0.5)
        ax.set_ylabel("error [m]")
        ax.set_title(title)
        ax.legend(loc="upper left", fontsize=8)
    axes[1].set_xticks(positions)
    axes[1].set_xticklabels([f"{l:g}" for l in lengths])
    axes[1].set_xlabel("segment length l [m]")
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
