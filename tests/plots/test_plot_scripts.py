#!/usr/bin/env python3
"""Unit tests of the report's plot scripts: no band from fewer than MIN_RUNS runs, the runs set
apart, and plot_report.py drawing several figures in one interpreter (one failing figure does not
stop the others).

usage: test_plot_scripts.py SCRIPTS_DIR OUT_DIR
"""
import csv
import os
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

    def test_wrong_command_line_exits_2(self):
        done = subprocess.run([sys.executable, os.path.join(SCRIPTS, "plot_report.py"), "x.csv"],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 2)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=1)
