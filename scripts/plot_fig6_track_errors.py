#!/usr/bin/env python3
"""Paper Fig. 6: on-track and off-track error per segment length, box plots (box 25-75 %,
whiskers 1.5 IQR), raw (grey), calibrated over all segments (blue) and calibrated over the
functional-window segments (green, the fit on those segments), in % of the segment length l
(signed) with the +-5 % (on-track) and +-2.5 % (off-track) limits. The y-limits follow the
whiskers (and the limit lines); the points beyond them are drawn as triangles at the axis edge
with their count, so a few degenerate segments (an off-track error tan(angle) |chord| where the
odometry barely moved) do not flatten every box. n: segments per box.

usage: plot_fig6_track_errors.py fig6_segments.csv out.png
"""
import sys

import numpy as np

from plot_common import figure_args, floats, load_or_placeholder, plt, save

VARIANTS = (
    (-0.26, "raw", "0.6", "raw"),
    (0.0, "calibrated", "tab:blue", "calibrated"),
    (0.26, "calibrated_functional", "tab:green", "calibrated, functional windows"),
)


def whiskers(values):
    """(low, high) whisker ends of a box plot (1.5 IQR, clipped to the data)."""
    q1, q3 = np.percentile(values, [25, 75])
    iqr = q3 - q1
    inside = values[(values >= q1 - 1.5 * iqr) & (values <= q3 + 1.5 * iqr)]
    return inside.min(), inside.max()


def panel(ax, groups_by_variant, lengths, band_pct, title):
    positions = np.arange(len(lengths))
    lows, highs = [-band_pct], [band_pct]
    for (offset, _, _, _), groups in zip(VARIANTS, groups_by_variant):
        for g in groups:
            if len(g):
                lo, hi = whiskers(g)
                lows.append(lo)
                highs.append(hi)
    lo, hi = min(lows), max(highs)
    pad = 0.08 * (hi - lo)
    y_lo, y_hi = lo - pad, hi + pad
    for (offset, name, colour, label), groups in zip(VARIANTS, groups_by_variant):
        if not any(len(g) for g in groups):
            continue
        box = ax.boxplot([g if len(g) else [np.nan] for g in groups], positions=positions + offset,
                         widths=0.22, whis=1.5, patch_artist=True, showfliers=False)
        for patch in box["boxes"]:
            patch.set_facecolor(colour)
            patch.set_alpha(0.6)
        for x, g in zip(positions + offset, groups):
            if not len(g):
                continue
            w_lo, w_hi = whiskers(g)
            fliers = g[(g < w_lo) | (g > w_hi)]
            shown = fliers[(fliers >= y_lo) & (fliers <= y_hi)]
            ax.plot(np.full(len(shown), x), shown, ".", color=colour, markersize=3)
            for beyond, edge, marker, va in ((fliers > y_hi, y_hi, "^", "top"),
                                             (fliers < y_lo, y_lo, "v", "bottom")):
                n = int(np.sum(beyond))
                if n:
                    ax.plot(x, edge, marker, color=colour, markersize=5, clip_on=False)
                    ax.annotate(str(n), (x, edge), xytext=(4, -9 if va == "top" else 3),
                                textcoords="offset points", fontsize=6, color=colour)
    for sign in (1, -1):
        ax.axhline(sign * band_pct, color="r", linestyle="--", linewidth=0.8)
    ax.text(1.005, band_pct, f"+{band_pct:g} %", transform=ax.get_yaxis_transform(), color="r",
            fontsize=7, va="center")
    ax.text(1.005, -band_pct, f"-{band_pct:g} %", transform=ax.get_yaxis_transform(), color="r",
            fontsize=7, va="center")
    ax.axhline(0.0, color="k", linewidth=0.5)
    ax.set_ylim(y_lo, y_hi)
    ax.set_ylabel("error [% of l]")
    ax.set_title(title, fontsize=10)
    ax.grid(True, axis="y", linewidth=0.3)
    ax.set_xticks(positions)
    ax.set_xticklabels([f"{l:g}\n" + "/".join(str(len(g[i])) for g in groups_by_variant)
                        for i, l in enumerate(lengths)], fontsize=7)


def main(argv=None):
    args = figure_args(__doc__, argv=argv)
    data = load_or_placeholder(args, "variant", "no segments")
    if data is None:
        return 0
    variant = np.array(data["variant"])
    length = floats(data["length_m"])
    on = floats(data["on_track_pct"])
    off = floats(data["off_track_pct"])
    defined = np.array([v == "1" for v in data["angle_defined"]])
    functional = np.array([v == "1" for v in data.get("functional", ["1"] * len(length))])
    lengths = sorted(set(length))
    fig, axes = plt.subplots(2, 1, figsize=(8, 7.4))
    for ax, values, band, title in (
        (axes[0], on, 5.0, "on-track error (L_true - L_odom) / l"),
        (axes[1], off, 2.5, "off-track error tan(angle) |chord| / l"),
    ):
        groups_by_variant = []
        for _, name, _, _ in VARIANTS:
            groups = []
            for l in lengths:
                sel = (variant == name) & (length == l) & np.isfinite(values)
                if name == "calibrated_functional":
                    sel &= functional
                if values is off:
                    sel &= defined
                groups.append(values[sel])
            groups_by_variant.append(groups)
        panel(ax, groups_by_variant, lengths, band, title)
    axes[1].set_xlabel("segment length l [m] (segments per box: raw/calibrated/functional)")
    handles = [plt.Line2D([], [], color=c, linewidth=6, alpha=0.6) for _, _, c, _ in VARIANTS]
    handles += [plt.Line2D([], [], color="r", linestyle="--", linewidth=0.8),
                plt.Line2D([], [], color="k", marker="^", linestyle="none", markersize=5)]
    labels = [v[3] for v in VARIANTS] + ["limit (+-5 % on, +-2.5 % off)",
                                         "beyond the axis (count)"]
    fig.legend(handles, labels, loc="upper center", ncol=3, fontsize=7, frameon=False)
    save(fig, args.out, rect=(0, 0, 1, 0.95))
    return 0


if __name__ == "__main__":
    sys.exit(main())
