#!/usr/bin/env python3
"""Paper Fig. 8: Cartesian error of the UAV body position in the wall frame, per component,
along the nominal (commanded) path's arc length: each run is sampled every 0.02 m of it, and the
median (line), 25-75 % and 10-90 % bands are taken over the runs at each point, only where at
least MIN_RUNS runs reach it (plot_common.py); the bottom axis counts them. Runs whose contact
phase failed or whose true path length is an outlier (plot_common.set_apart) are drawn apart as
thin grey lines, named in the legend. Beyond the last point of MIN_RUNS runs the remaining runs
are drawn one by one (thin blue).

usage: plot_fig8_body_error.py fig8_body_error.csv out.png
"""
import sys

import numpy as np

from plot_common import (MIN_RUNS, apart_label, count_axis, figure_args, floats,
                         load_or_placeholder, plt, read_runs, resample_runs, run_percentiles,
                         save, set_apart)

STEP_M = 0.02


def main(argv=None):
    args = figure_args(__doc__, argv=argv)
    data = load_or_placeholder(args, "run", "no contact phase")
    if data is None:
        return 0
    run = np.array(data["run"])
    nominal = "s_nominal_m" in data
    s = floats(data["s_nominal_m" if nominal else "s_m"])
    keys = ("ex_m", "ey_m", "ez_m")
    values = {k: floats(data[k]) for k in keys}
    apart = set_apart(read_runs(args.data))
    pooled = ~np.isin(run, list(apart))
    grid = np.arange(0.0, (s[pooled].max() if np.any(pooled) else 0.0) + STEP_M, STEP_M)
    matrices, names = resample_runs(run[pooled], s[pooled], {k: v[pooled] for k, v in values.items()},
                                    grid)
    fig, axes = plt.subplots(4, 1, figsize=(8, 8.2), sharex=True,
                             gridspec_kw={"height_ratios": [3, 3, 3, 1.2]})
    for ax, key, label in zip(axes, keys, ("x", "y", "z")):
        q, count = run_percentiles(matrices[key])
        if np.any(count >= MIN_RUNS):
            ax.fill_between(grid, q[10], q[90], color="tab:blue", alpha=0.2,
                            label=f"10-90 % over the runs at each point (count below)")
            ax.fill_between(grid, q[25], q[75], color="tab:blue", alpha=0.4, label="25-75 %")
            ax.plot(grid, q[50], "k-", label="median")
        few = count < MIN_RUNS
        if np.any(few & (count > 0)):
            for k in range(len(names)):
                y = np.where(few, matrices[key][k], np.nan)
                ax.plot(grid, y, "-", color="tab:blue", linewidth=0.6)
            ax.plot([], [], "-", color="tab:blue", linewidth=0.6,
                    label=f"single runs where < {MIN_RUNS} reach")
        for r in apart:
            sel = run == r
            ax.plot(s[sel], values[key][sel], "-", color="0.6", linewidth=0.6)
        if apart:
            ax.plot([], [], "-", color="0.6", linewidth=0.6, label=apart_label(apart))
        ax.axhline(0.0, color="k", linewidth=0.5)
        ax.set_ylabel(f"e_{label} [m]")
        ax.grid(True, linewidth=0.3)
        # the axis follows the pooled runs; a set-apart run beyond it is clipped
        lo = np.nanmin([np.nanmin(matrices[key]), 0.0]) if np.any(~np.isnan(matrices[key])) else -0.01
        hi = np.nanmax([np.nanmax(matrices[key]), 0.0]) if np.any(~np.isnan(matrices[key])) else 0.01
        pad = 0.1 * max(hi - lo, 1e-3)
        ax.set_ylim(lo - pad, hi + pad)
    _, count = run_percentiles(matrices["ex_m"])
    # where runs end (a shorter path shape), the pool changes: marked on every axis
    for c in np.nonzero(np.diff(count) != 0)[0]:
        if count[c + 1] == 0 or abs(int(count[c + 1]) - int(count[c])) < 2:
            continue
        for ax in axes:
            ax.axvline(grid[c + 1], color="0.4", linestyle="--", linewidth=0.7)
        axes[3].annotate(f"{count[c]} -> {count[c + 1]} runs", (grid[c + 1], count[c + 1]),
                         xytext=(3, 4), textcoords="offset points", fontsize=7)
    count_axis(axes[3], grid, count, len(names),
               xlabel="nominal arc length along the commanded path [m]" if nominal
               else "true distance travelled on the wall [m]")
    axes[0].legend(fontsize=7, loc="upper left")
    pooled_text = (f"bands pool up to {int(count.max())} runs" if np.any(count >= MIN_RUNS)
                   else f"no bands: {len(names)} runs, fewer than {MIN_RUNS}")
    axes[0].set_title(f"body error p_SB,est - p_SB,true: {pooled_text} ({len(apart)} set apart)",
                      fontsize=11)
    if len(grid):
        axes[3].set_xlim(0.0, grid[-1])
    save(fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
