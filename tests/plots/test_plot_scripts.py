#!/usr/bin/env python3
"""Unit tests of the report's plot scripts: no band from fewer than MIN_RUNS runs, the runs set
apart, plot_report.py drawing several figures in one interpreter and in forked workers (one
failing figure does not stop the others), also as they arrive on its stdin, the fault windows
and slip spans every time axis shades, the key beside a run's timeline, a run's figures (plot_run.py) with and without a contact phase, and a dense sweep map
(plot_sweep.py) without numbers in its cells and with thinned tick labels.

usage: test_plot_scripts.py SCRIPTS_DIR OUT_DIR
"""
import csv
import json
import os
import signal
import subprocess
import sys
import unittest

SCRIPTS, OUT = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
sys.path.insert(0, SCRIPTS)
import numpy as np  # noqa: E402

import plot_common  # noqa: E402


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def small_batch(folder, runs, long_run=None):
    """fig7_stations.csv, fig8_body_error.csv and figure_runs.csv of `runs` line runs of 1 m;
    `long_run` (an index) flies a 2.4 m true path."""
    os.makedirs(folder, exist_ok=True)
    stations, errors, table = [], [], []
    for k in range(runs):
        name = f"set1_line_0deg-seed{101 + k}"
        for i in range(11):
            s = 0.1 * i
            stations.append(["line", name, s, s, 0.001 * k, s * 0.98, 0.002 * k, s, s, 0])
        for i in range(101):
            s = 0.01 * i
            errors.append([name, s, 0.01 * s * k, 0.001, -0.002 * k, s])
        true_m = 2.4 if k == long_run else 1.0
        table.append(["line", name, true_m, 1.0, 0.98, 1.0])
    write_csv(os.path.join(folder, "fig7_stations.csv"),
              ["group", "run", "station_m", "true_x_m", "true_z_m", "est_x_m", "est_z_m",
               "true_s_m", "des_x_m", "des_z_m"], stations)
    write_csv(os.path.join(folder, "fig8_body_error.csv"),
              ["run", "s_m", "ex_m", "ey_m", "ez_m", "s_nominal_m"], errors)
    write_csv(os.path.join(folder, "figure_runs.csv"),
              ["group", "run", "path_true_m", "path_nominal_m", "path_est_m", "contact_fraction"],
              table)
    return folder


class Bands(unittest.TestCase):
    def test_no_percentile_from_fewer_runs_than_the_minimum(self):
        few = np.random.default_rng(1).normal(size=(plot_common.MIN_RUNS - 1, 20))
        stats, count = plot_common.run_percentiles(few)
        self.assertTrue(np.all(np.isnan(stats[50])))
        self.assertTrue(np.all(count == plot_common.MIN_RUNS - 1))

    def test_percentiles_only_where_enough_runs_reach(self):
        m = np.ones((plot_common.MIN_RUNS, 10))
        m[1:, 6:] = np.nan  # only one run reaches the last four points
        stats, count = plot_common.run_percentiles(m)
        self.assertTrue(np.all(np.isfinite(stats[50][:6])))
        self.assertTrue(np.all(np.isnan(stats[50][6:])))
        self.assertEqual(list(count[5:7]), [plot_common.MIN_RUNS, 1])

    def test_resample_gives_one_value_per_run_and_point(self):
        run = np.array(["a"] * 3 + ["b"] * 2)
        s = np.array([0.0, 0.1, 0.2, 0.0, 0.1])
        v = np.array([1.0, 2.0, 3.0, 10.0, 20.0])
        m, names = plot_common.resample_runs(run, s, {"v": v}, np.array([0.0, 0.1, 0.2]))
        self.assertEqual(names, ["a", "b"])
        np.testing.assert_array_equal(m["v"][0], [1, 2, 3])
        self.assertTrue(np.isnan(m["v"][1][2]))


class SetApart(unittest.TestCase):
    def test_path_length_outlier_and_lost_contact(self):
        runs = {f"r{k}": {"group": "line", "path_true_m": "1.0", "contact_fraction": "1"}
                for k in range(6)}
        runs["r1"]["path_true_m"] = "2.38"
        runs["r2"]["contact_fraction"] = "0.3"
        self.assertEqual(sorted(plot_common.set_apart(runs)), ["r1", "r2"])

    def test_groups_are_judged_apart(self):
        runs = {"l": {"group": "line", "path_true_m": "1.0"},
                "s": {"group": "sine", "path_true_m": "1.4"}}
        self.assertEqual(plot_common.set_apart(runs), {})


class Scripts(unittest.TestCase):
    def report(self, folder, figures):
        argv = [sys.executable, os.path.join(SCRIPTS, "plot_report.py")]
        for script, data, png in figures:
            argv += ["--figure", script, os.path.join(folder, data), os.path.join(folder, png)]
        return subprocess.run(argv, capture_output=True, text=True)

    def test_two_runs_draw_without_bands(self):
        folder = small_batch(os.path.join(OUT, "two"), 2)
        done = self.report(folder, [("plot_fig7_wall_paths.py", "fig7_stations.csv", "fig7.png"),
                                    ("plot_fig8_body_error.py", "fig8_body_error.csv", "fig8.png")])
        self.assertEqual(done.returncode, 0, done.stderr)
        for png in ("fig7.png", "fig8.png"):
            self.assertGreater(os.path.getsize(os.path.join(folder, png)), 1000)

    def test_campaign_like_batch_with_an_outlier(self):
        folder = small_batch(os.path.join(OUT, "eight"), 8, long_run=4)
        done = self.report(folder, [("plot_fig7_wall_paths.py", "fig7_stations.csv", "fig7.png"),
                                    ("plot_fig8_body_error.py", "fig8_body_error.csv", "fig8.png")])
        self.assertEqual(done.returncode, 0, done.stderr)

    def test_one_failing_figure_does_not_stop_the_others(self):
        folder = small_batch(os.path.join(OUT, "fail"), 2)
        done = self.report(folder, [("plot_fig7_wall_paths.py", "missing.csv", "bad.png"),
                                    ("plot_fig8_body_error.py", "fig8_body_error.csv", "ok.png")])
        self.assertEqual(done.returncode, 1)
        self.assertIn("plot_fig7_wall_paths.py failed", done.stderr)
        self.assertTrue(os.path.exists(os.path.join(folder, "ok.png")))

    def test_stdin_draws_each_figure_line_and_names_a_malformed_one(self):
        folder = small_batch(os.path.join(OUT, "stdin"), 2)
        lines = [json.dumps(["plot_fig7_wall_paths.py", os.path.join(folder, "fig7_stations.csv"),
                             os.path.join(folder, "fig7.png")]),
                 "not json",
                 json.dumps(["plot_fig8_body_error.py", os.path.join(folder, "fig8_body_error.csv"),
                             os.path.join(folder, "fig8.png")])]
        ready_read, ready_write = os.pipe()
        done = subprocess.run(
            [sys.executable, os.path.join(SCRIPTS, "plot_report.py"), "-j", "2", "--progress",
             "--ready-fd", str(ready_write), "--stdin"], input="\n".join(lines) + "\n",
            capture_output=True, text=True, pass_fds=(ready_write,))
        os.close(ready_write)
        with os.fdopen(ready_read) as ready:
            self.assertEqual(ready.read(), "ready\n", "the ready line once matplotlib imported")
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertIn("stdin line 2: not a figure", done.stderr)
        self.assertIn("[3/3] figures and pages drawn", done.stderr)
        for png in ("fig7.png", "fig8.png"):
            self.assertGreater(os.path.getsize(os.path.join(folder, png)), 1000)

    def test_stdin_and_figures_on_the_command_line_do_not_mix(self):
        done = subprocess.run([sys.executable, os.path.join(SCRIPTS, "plot_report.py"), "--stdin",
                               "--figure", "plot_fig7_wall_paths.py", "a.csv", "a.png"],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 2)

    def test_an_interrupt_ends_a_waiting_stdin_session_at_once_and_quietly(self):
        # as Ctrl-C during a batch's last runs, when tacsim batch --plots has started the
        # interpreter early: exit 130, no Python traceback on the terminal
        ready_read, ready_write = os.pipe()
        session = subprocess.Popen(
            [sys.executable, os.path.join(SCRIPTS, "plot_report.py"), "--ready-fd",
             str(ready_write), "--stdin"], stdin=subprocess.PIPE, stderr=subprocess.PIPE,
            text=True, pass_fds=(ready_write,))
        os.close(ready_write)
        with os.fdopen(ready_read) as ready:
            self.assertEqual(ready.read(5), "ready", "the session imported matplotlib")
        session.send_signal(signal.SIGINT)
        _, stderr = session.communicate(timeout=30)
        self.assertEqual(session.returncode, 130, stderr)
        self.assertNotIn("Traceback", stderr)

    def test_wrong_command_line_exits_2(self):
        done = subprocess.run([sys.executable, os.path.join(SCRIPTS, "plot_report.py"), "x.csv"],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 2)


class SweepMaps(unittest.TestCase):
    def grid(self, nx, ny, incomplete=()):
        """A heat map of nx x ny points, value 100 except the `incomplete` (x, y) cells."""
        import plot_sweep  # noqa: E402 (imports matplotlib, Agg)
        xs = [str(x) for x in range(nx)]
        ys = [str(200 + 40 * y) for y in range(ny)]
        keys = [(x, y) for y in ys for x in xs]
        points = type("P", (), {})()
        points.axes = {"x": [k[0] for k in keys], "y": [k[1] for k in keys]}
        points.mean = np.array([50.0 if (int(x), ys.index(y)) in incomplete else 100.0
                                for x, y in keys])
        points.incomplete = [(int(x), ys.index(y)) in incomplete for x, y in keys]
        points.note = ["crash" if bad else "" for bad in points.incomplete]
        fig, ax = plot_sweep.plt.subplots()
        plot_sweep.heat_map(ax, points, list(range(len(keys))), "x", "y", 0.0, 100.0, "m")
        return fig, ax

    def test_small_map_numbers_every_cell(self):
        fig, ax = self.grid(3, 2, incomplete={(1, 1)})
        self.assertEqual(len(ax.texts), 6, "a number in each of the 6 cells")
        self.assertEqual(len(ax.patches), 1, "the incomplete cell's hatch")
        self.assertEqual(len(ax.get_xticks()), 3)

    def test_dense_map_keeps_the_failures_and_thins_the_ticks(self):
        fig, ax = self.grid(51, 26, incomplete={(10, 2), (40, 20)})
        self.assertEqual(len(ax.texts), 0, "no numbers in a dense map's cells")
        self.assertEqual(len(ax.patches), 2, "every incomplete cell still hatched")
        self.assertLessEqual(len(ax.get_xticks()), 11, "x tick labels")
        self.assertLessEqual(len(ax.get_yticks()), 11, "y tick labels")
        labels = [t.get_text() for t in ax.get_xticklabels()]
        self.assertEqual(labels[0], "0", "the first value is labelled")


def run_data(folder, contact=True):
    """The per-run figure data of a 10 s flight: a slip fault window 4-6 s, true slip 4.5-5.5 s,
    two failed encoder reads; without `contact` no contact phase (no path, no segments)."""
    os.makedirs(folder, exist_ok=True)
    rows, path = [], []
    for i in range(201):
        t = 0.05 * i
        phase = contact and t >= 2.0
        rows.append([t, 5, int(phase), 180.0, 180.0, 14.6 if i in (90, 110) else 0.1,
                     int(i in (90, 110)), 2.5 if phase else 0.0, 0.02 if 4.5 <= t < 5.5 else 0.0,
                     0.0, int(4.5 <= t < 5.5), 0, int(4.0 <= t < 6.0), 0.001 * t if phase else ""])
        if phase:
            path.append([t, 0.1 * (t - 2), 0.0, 0.098 * (t - 2), 0.001, 0.1 * (t - 2), 0.0, 1])
    write_csv(os.path.join(folder, "run_timeline.csv"),
              ["t_s", "mission_state", "in_contact", "yaw_WB_deg", "yaw_WS_deg", "theta_deg",
               "encoder_read_failed", "compression_mm", "slip_x19_mps", "slip_x13_mps",
               "true_slip", "est_slip", "fault_flags", "tcp_error_m"], rows)
    write_csv(os.path.join(folder, "run_wall_path.csv"),
              ["t_s", "true_x_m", "true_z_m", "est_x_m", "est_z_m", "des_x_m", "des_z_m",
               "in_contact"], path)
    segments = [[0.1, 2.0 + k, 3.0 + k, 2.0 if k != 3 else 60.0, 0.5, 1, 1] for k in range(6)]
    write_csv(os.path.join(folder, "run_segments.csv"),
              ["length_m", "t_begin_s", "t_end_s", "on_track_pct", "off_track_pct",
               "angle_defined", "functional"], segments if contact else [])
    write_csv(os.path.join(folder, "run_top_view.csv"),
              ["t_s", "true_x_m", "true_y_m", "est_x_m", "est_y_m"],
              [[p[0], -p[1], 1.5, -p[3], 1.5] for p in path])
    with open(os.path.join(folder, "events.csv"), "w") as f:
        f.write("t_s,type,detail\n4.0,fault_start,faults[0] slip severity=0.5\n"
                "6.0,fault_stop,faults[0] slip\n8.0,fault_start,faults[1] tick_loss p=0.1\n")
    return folder


class TimeAxes(unittest.TestCase):
    def test_fault_windows_from_events(self):
        folder = run_data(os.path.join(OUT, "windows"))
        windows = plot_common.fault_windows(os.path.join(folder, "events.csv"), 10.0)
        # a window still open at the end of the log stops there
        self.assertEqual(windows, [(0, "slip", 4.0, 6.0), (1, "tick_loss", 8.0, 10.0)])
        self.assertEqual(plot_common.fault_windows(os.path.join(folder, "none.csv"), 1.0), [])

    def test_spans_of_flags(self):
        t = [0, 1, 2, 3, 4, 5]
        self.assertEqual(plot_common.spans(t, [0, 1, 1, 0, 1, 1]), [(1, 3), (4, 5)])
        self.assertEqual(plot_common.spans(t, [0] * 6), [])

    def test_every_window_and_slip_span_is_shaded_once_per_kind(self):
        import matplotlib.pyplot as plt  # noqa: E402
        fig, ax = plt.subplots()
        windows = [(0, "slip", 1.0, 2.0), (1, "slip", 5.0, 6.5), (2, "tick_loss", 3.0, 4.0)]
        plot_common.shade_windows(ax, windows, slip=[(1.2, 1.4), (5.1, 5.3)])
        spans = {c.get_label(): [tuple(p.get_extents().bounds) for p in c.get_paths()]
                 for c in ax.collections}
        self.assertEqual(sorted(spans), ["slip window", "tick_loss window", "true slip"])
        # x extents in data units (the paths are in (x data, y axes) coordinates)
        self.assertEqual([(round(x, 6), round(w, 6)) for x, _, w, _ in spans["slip window"]],
                         [(1.0, 1.0), (5.0, 1.5)])
        self.assertEqual(len(spans["true slip"]), 2)
        plt.close(fig)

    def test_the_key_shows_each_labelled_artist_in_its_own_style(self):
        import matplotlib.colors as mcolors  # noqa: E402
        import matplotlib.pyplot as plt  # noqa: E402
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1], "--", color="tab:orange", lw=1.5, label="dashed line")
        ax.plot([0.5], [0.5], "x", color="r", label="marks only")
        ax.hlines([0.2], [0.0], [1.0], color="tab:blue", lw=2.0, label="segments")
        plot_common.shade_windows(ax, [(0, "slip", 0.2, 0.4)], slip=[(0.6, 0.7)])
        ax.plot([0, 1], [1, 0], color="k")  # no label: not in the key
        lines_before = len(ax.lines)
        plot_common.draw_key(ax)
        self.assertEqual([t.get_text() for t in ax.texts],
                         ["dashed line", "marks only", "segments", "slip window", "true slip"])
        samples = ax.lines[lines_before:]
        self.assertEqual([line.get_linestyle() for line in samples], ["--", "None", "-"])
        self.assertEqual(samples[1].get_marker(), "x")
        self.assertTrue(mcolors.same_color(samples[0].get_color(), "tab:orange"))
        self.assertEqual(samples[2].get_linewidth(), 2.0)
        boxes = ax.patches
        self.assertEqual(len(boxes), 2, "a patch sample per window kind and the slip spans")
        self.assertEqual(boxes[1].get_hatch(), "////")
        # every entry a line further down, beside the axes
        heights = [t.get_transform().transform((1.0, 1.0))[1] for t in ax.texts]
        self.assertEqual(heights, sorted(heights, reverse=True))
        self.assertEqual(len(set(heights)), len(heights))
        plt.close(fig)

    def test_limits_leave_outliers_out(self):
        lo, hi = plot_common.clipped_limits(np.array([1.0] * 40 + [-2300.0]), floor=5.0)
        self.assertGreater(lo, -100.0)
        self.assertGreaterEqual(hi, 5.0)


class RunFigures(unittest.TestCase):
    def draw(self, folder):
        return subprocess.run(
            [sys.executable, os.path.join(SCRIPTS, "plot_run.py"), folder, folder, "--title", "r",
             "--events", os.path.join(folder, "events.csv"), "--t-contact", "2", "--t-end", "8",
             "--band-deg", "2", "--wall-x", "0", "--wall-y", "2", "--wall-yaw-deg", "0"],
            capture_output=True, text=True)

    def test_a_run_with_contact_draws_both_figures(self):
        folder = run_data(os.path.join(OUT, "run"))
        done = self.draw(folder)
        self.assertEqual(done.returncode, 0, done.stderr)
        for svg in ("run_timeline.svg", "run_paths.svg"):
            path = os.path.join(folder, svg)
            self.assertGreater(os.path.getsize(path), 10000)
            with open(path) as f:
                self.assertIn("<svg", f.read(), f"{svg} is not an SVG")

    def test_a_runs_figures_keep_their_text_and_are_the_same_file_when_redrawn(self):
        folder = run_data(os.path.join(OUT, "redrawn"))
        self.assertEqual(self.draw(folder).returncode, 0)
        with open(os.path.join(folder, "run_timeline.svg")) as f:
            first = f.read()
        # the legend's words are <text> the browser draws, not glyph outlines
        self.assertRegex(first, r"<text[^>]*>[^<]*revolute joint theta")
        self.assertEqual(self.draw(folder).returncode, 0)
        with open(os.path.join(folder, "run_timeline.svg")) as f:
            self.assertEqual(f.read(), first, "run_timeline.svg differs when drawn again")

    def test_a_run_without_contact_still_has_its_timeline(self):
        folder = run_data(os.path.join(OUT, "no_contact"), contact=False)
        done = self.draw(folder)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertGreater(os.path.getsize(os.path.join(folder, "run_timeline.svg")), 10000)
        self.assertTrue(os.path.exists(os.path.join(folder, "run_paths.svg")))  # a placeholder

    def test_workers_draw_every_figure_and_name_the_failed_one(self):
        folder = run_data(os.path.join(OUT, "workers"))
        two = small_batch(os.path.join(OUT, "workers_batch"), 2)
        argv = [sys.executable, os.path.join(SCRIPTS, "plot_report.py"), "-j", "2", "--progress",
                "--figure", "plot_run.py", folder, folder, "--title", "run1",
                "--figure", "plot_fig8_body_error.py", os.path.join(two, "fig8_body_error.csv"),
                os.path.join(two, "fig8.png"),
                "--figure", "plot_fig7_wall_paths.py", os.path.join(two, "missing.csv"),
                os.path.join(two, "bad.png")]
        done = subprocess.run(argv, capture_output=True, text=True)
        self.assertEqual(done.returncode, 1)
        self.assertIn("plot_fig7_wall_paths.py failed", done.stderr)
        self.assertIn("[3/3] figures and pages drawn", done.stderr)
        self.assertTrue(os.path.exists(os.path.join(two, "fig8.png")))
        self.assertTrue(os.path.exists(os.path.join(folder, "run_timeline.svg")))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=1)
