#!/usr/bin/env python3
"""The figures of one run folder, drawn by `tacsim report` for a run and for every run of a batch
from the data it writes into RUN/plots/data:

- run_timeline.svg, the whole flight on one time axis: the yaws of the UAV and the wall (as paper
  Fig. 9), the revolute joint theta with every failed encoder read (red crosses, and red ticks
  along the yaw axis), the on/off-track error of each 0.1 m segment over its time span (in % of
  its length, limits from the percentiles, the values beyond drawn at the edge with their count),
  the TCP error in the wall plane, and the spring compression with the estimator's slip flags.
  On every axis the fault windows of events.csv are shaded (by type), the spans where a ball
  truly slipped are hatched, and t_c, the alignment and the end of the path are dotted lines.
- run_paths.svg: the top view of the body (as paper Fig. 10) and the TCP path on the wall in S
  (true, estimated, commanded), the true path's points inside a fault window marked.

SVG (text as text), not PNG: they are looked at in a browser, on the run's report page, and a
campaign draws them for every run: without rasterising and PNG encoding they cost a third less.

usage: plot_run.py DATA_DIR OUT_DIR [--title T] [--events events.csv] [--t-contact S]
                   [--t-aligned S] [--t-end S] [--band-deg D] [--wall-x X] [--wall-y Y]
                   [--wall-yaw-deg D]
"""
import argparse
import os
import sys

import numpy as np

from plot_common import (clipped_limits, draw_key, empty_figure, fault_windows, floats,
                         read_csv, reused_subplots, save_as_is, shade_windows, spans)

SEGMENT_M = 0.1  # the segment length of the track-error panel


def parse(argv):
    parser = argparse.ArgumentParser(usage=__doc__)
    parser.add_argument("data")
    parser.add_argument("out")
    parser.add_argument("--title", default="")
    parser.add_argument("--events", default=None)
    for name in ("t-contact", "t-aligned", "t-end", "band-deg", "wall-x", "wall-y",
                 "wall-yaw-deg"):
        parser.add_argument(f"--{name}", type=float, default=None)
    return parser.parse_args(argv)


def mark_times(ax, args, label):
    """t_c, the alignment and the end of the path as dotted lines (in the key when `label`)."""
    for value, name, colour in ((args.t_contact, "t_c", "k"), (args.t_aligned, "aligned", "m"),
                                (args.t_end, "end of path", "tab:brown")):
        if value is not None:
            ax.axvline(value, color=colour, linestyle=":", linewidth=1.0,
                       label=name if label else None)


def yaw_panels(ax_yaw, ax_theta, d, args):
    t, theta = d["t"], floats(d["theta_deg"])
    failed = np.array([v == "1" for v in d["encoder_read_failed"]])
    ax_yaw.plot(t, floats(d["yaw_WB_deg"]), lw=1.0, label="UAV yaw gamma_WB")
    ax_yaw.plot(t, floats(d["yaw_WS_deg"]), "--", lw=1.0, label="wall yaw gamma_WS")
    ax_yaw.set_ylabel("yaw [deg]")
    ax_theta.plot(t, theta, color="tab:green", lw=1.0, label="revolute joint theta")
    if np.any(failed):
        n = int(np.sum(failed))
        ax_theta.plot(t[failed], theta[failed], "x", color="r", markersize=5,
                      label=f"failed encoder read ({n})")
        ax_yaw.plot(t[failed], np.zeros(n), "|", color="r", markersize=8,
                    transform=ax_yaw.get_xaxis_transform(), label="failed encoder read")
    if args.band_deg is not None:
        for sign in (1, -1):
            ax_theta.axhline(sign * args.band_deg, color="r", linestyle=":", linewidth=0.8,
                             label="theta band" if sign > 0 else None)
    ax_theta.set_ylabel("theta [deg]")


def track_panel(ax, segments):
    """Each segment's on/off-track error as a step over its time span, clipped to the axis."""
    ax.set_ylabel(f"track error\n[% of {SEGMENT_M:g} m]")
    if not segments.get("length_m"):
        ax.text(0.5, 0.5, "no segments", transform=ax.transAxes, ha="center", va="center")
        return
    sel = np.isclose(floats(segments["length_m"]), SEGMENT_M)
    t0, t1 = floats(segments["t_begin_s"])[sel], floats(segments["t_end_s"])[sel]
    on = floats(segments["on_track_pct"])[sel]
    off = floats(segments["off_track_pct"])[sel]
    defined = np.array([v == "1" for v in segments["angle_defined"]])[sel]
    off = np.where(defined, off, np.nan)
    lo, hi = clipped_limits(np.concatenate([on, off]), floor=5.0)
    for values, colour, name in ((on, "tab:blue", "on-track"), (off, "tab:red", "off-track")):
        beyond = np.sum((values < lo) | (values > hi))
        label = f"{name} ({beyond} beyond the axis)" if beyond else name
        ax.hlines(np.clip(values, lo, hi), t0, t1, color=colour, lw=2.0, label=label)
    for limit in (5.0, -5.0):
        ax.axhline(limit, color="0.4", linestyle="--", linewidth=0.6,
                   label="+-5 %" if limit > 0 else None)
    ax.set_ylim(lo, hi)


def contact_panel(ax, d):
    t = d["t"]
    ax.plot(t, floats(d["compression_mm"]), color="tab:purple", lw=1.0)  # named by the y label
    est = np.array([v != "0" for v in d["est_slip"]])
    if np.any(est):
        ax.plot(t[est], np.full(int(np.sum(est)), 0.03), "|", color="k", markersize=6,
                transform=ax.get_xaxis_transform(), label=f"estimator slip flag ({np.sum(est)})")
    ax.set_ylabel("spring\ncompression [mm]")


def timeline(args, d, windows):
    out = os.path.join(args.out, "run_timeline.svg")
    if not d.get("t_s"):
        empty_figure(out, "no log rows")
        return
    d["t"] = t = floats(d["t_s"])
    slip = spans(t, [v == "1" for v in d["true_slip"]])
    segments = read_csv(os.path.join(args.data, "run_segments.csv"))
    fig, axes = reused_subplots(5, 1, figsize=(11, 11), sharex=True)
    yaw_panels(axes[0], axes[1], d, args)
    track_panel(axes[2], segments)
    tcp = np.array([float(v) * 100 if v else np.nan for v in d["tcp_error_m"]])
    axes[3].plot(t, tcp, color="tab:cyan", lw=1.0)
    axes[3].set_ylabel("TCP error [cm]\n|p_SO,est - p_SO,true|")
    contact_panel(axes[4], d)
    axes[4].set_xlabel("t [s]")
    for k, ax in enumerate(axes):
        shade_windows(ax, windows, slip, label=k == 0)  # the shared marks in the first key
        mark_times(ax, args, label=k == 0)
        ax.set_xlim(t[0], t[-1])
        ax.grid(True, linewidth=0.3)
        if k < len(axes) - 1:  # the shared time axis is read on the last panel and the grid
            ax.tick_params(axis="x", bottom=False)
    axes[0].set_title(f"timeline: {args.title}")
    fig.subplots_adjust(left=0.08, right=0.74, top=0.96, bottom=0.05, hspace=0.12)
    for ax in axes:
        draw_key(ax)
    save_as_is(fig, out)


def top_view(ax, data, args):
    top = read_csv(os.path.join(data, "run_top_view.csv"))
    tx, ty = floats(top["true_x_m"]), floats(top["true_y_m"])
    ax.plot(tx, ty, "k-", label="true (mocap)")
    ax.plot(floats(top["est_x_m"]), floats(top["est_y_m"]), "b-", label="estimated")
    ax.plot(tx[0], ty[0], "ko", fillstyle="none", label="start")
    if None not in (args.wall_x, args.wall_y, args.wall_yaw_deg):
        u = np.array([np.cos(np.radians(args.wall_yaw_deg)), np.sin(np.radians(args.wall_yaw_deg))])
        along = (tx - args.wall_x) * u[0] + (ty - args.wall_y) * u[1]
        ends = np.array([args.wall_x, args.wall_y]) + np.outer(
            [min(along.min(), 0.0) - 0.2, max(along.max(), 0.0) + 0.2], u)
        ax.plot(ends[:, 0], ends[:, 1], color="tab:brown", linewidth=3, alpha=0.6, label="wall")
    ax.set(xlabel="x_W [m]", ylabel="y_W [m]", title="top view (contact phase)")


def wall_view(ax, data, windows):
    path = read_csv(os.path.join(data, "run_wall_path.csv"))
    t = floats(path["t_s"])
    tx, tz = floats(path["true_x_m"]), floats(path["true_z_m"])
    ax.plot(floats(path["des_x_m"]), floats(path["des_z_m"]), "k--", lw=1.0, label="commanded")
    ax.plot(tx, tz, color="tab:blue", lw=1.5, label="true TCP")
    ax.plot(floats(path["est_x_m"]), floats(path["est_z_m"]), color="tab:red", lw=1.0,
            label="estimated p_SO")
    inside = np.zeros(len(t), dtype=bool)
    for _, _, start, stop in windows:
        inside |= (t >= start) & (t <= stop)
    if np.any(inside):  # under the lines, so the estimate stays visible
        ax.plot(tx[inside], tz[inside], "o", color="tab:orange", markersize=5, alpha=0.35,
                zorder=1, markeredgewidth=0, label="true TCP in a fault window")
    ax.set(xlabel="x_S [m]", ylabel="z_S [m]", title="path on the wall (S)")


def paths(args, windows):
    out = os.path.join(args.out, "run_paths.svg")
    if not read_csv(os.path.join(args.data, "run_wall_path.csv")).get("t_s"):
        empty_figure(out, "no contact phase: no path on the wall")
        return
    fig, axes = reused_subplots(1, 2, figsize=(12, 6))
    top_view(axes[0], args.data, args)
    wall_view(axes[1], args.data, windows)
    for ax in axes:
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, linewidth=0.3)
    fig.suptitle(args.title)
    fig.subplots_adjust(left=0.07, right=0.98, top=0.9, bottom=0.27, wspace=0.25)
    for ax in axes:  # under the x label, clear of the paths
        draw_key(ax, x=0.0, y=-0.15)
    save_as_is(fig, out)


def main(argv=None):
    args = parse(argv)
    os.makedirs(args.out, exist_ok=True)
    d = read_csv(os.path.join(args.data, "run_timeline.csv"))
    windows = fault_windows(args.events, float(d["t_s"][-1]) if d.get("t_s") else 0.0)
    timeline(args, d, windows)
    paths(args, windows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
