// tacsim report RUN_DIR|BATCH_DIR [--out DIR] [--no-plots] [--no-calibration] [--plot-run NAME]
//   [--python PATH] [--scripts DIR]
// Tables in the paper's Table II layout (summary.md, summary.csv, summary.json) and the plots of
// paper Figs. 6-10 (PNG, drawn by scripts/plot_*.py).
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/plot_runner.h"
#include "app/run_folder.h"
#include "app/run_inputs.h"
#include "core/rotation.h"
#include "metrics/calibration.h"
#include "metrics/replay.h"
#include "metrics/report.h"
#include "metrics/report_figures.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

struct ReportOptions {
  std::string dir;
  std::string out_dir;
  bool no_plots = false;
  bool no_calibration = false;
  int median_window = 3;
  std::string plot_run;
  std::string python;
  std::string scripts_dir;
};

// a scored run with what the figures and the calibration need
struct ScoredRun {
  size_t report_index = 0;
  LoadedRun loaded;
  metrics::PhaseSamples samples;
};

std::string Str(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

double JsonNumber(const nlohmann::json& j, const std::string& key, const std::string& file) {
  const nlohmann::json* value = &j;
  std::string path;
  size_t start = 0;
  while (start <= key.size()) {
    const size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!value->is_object() || !value->contains(part)) {
      throw InputError(file + ": missing key '" + key + "'");
    }
    value = &(*value)[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (!value->is_number()) throw InputError(file + ": key '" + key + "' is not a number");
  return value->get<double>();
}

// reads every run folder; the scored ones also get their log
std::vector<metrics::ReportRun> LoadRuns(const std::vector<std::string>& dirs,
                                         std::vector<ScoredRun>* scored,
                                         std::vector<std::string>* groups) {
  std::vector<metrics::ReportRun> runs;
  for (const std::string& dir : dirs) {
    const std::string metrics_path = (fs::path(dir) / "metrics.json").string();
    const nlohmann::json j = LoadMetricsJson(dir);
    metrics::ReportRun run;
    run.dir = fs::path(dir).filename().string();
    if (!j.contains("name") || !j["name"].is_string()) {
      throw InputError(metrics_path + ": missing key 'name'");
    }
    run.name = j["name"].get<std::string>();
    run.seed = j.value("seed", int64_t{0});
    const std::string status = j.value("status", std::string("?"));
    const bool contact = j.contains("t_contact_s") && j["t_contact_s"].is_number();
    bool has_scenario = false;
    const Scenario scenario = LoadRunScenario(dir, {}, run.name, &has_scenario);
    if (!has_scenario) {
      std::cerr << "tacsim report: warning: " << dir
                << " has no scenario.yaml: default estimator parameters, no paper set\n";
    }
    run.paper_set = scenario.paper_set;
    if (status != "ok") {
      run.failure = "status " + status;
      if (j.contains("failure") && j["failure"].is_object()) {
        run.failure += " (" + j["failure"].value("reason", std::string()) + ")";
      }
    } else if (!contact) {
      run.failure = "no stable contact";
    } else {
      run.scored = true;
      run.yaw_error_mean_deg = JsonNumber(j, "yaw_error_deg.mean", metrics_path);
      run.coverage_pct = JsonNumber(j, "coverage_pct", metrics_path);
      ScoredRun s;
      s.report_index = runs.size();
      s.loaded = LoadRunFolder(dir, false);
      s.samples = metrics::ExtractPhase(s.loaded.rows, s.loaded.phase,
                                        s.loaded.scenario.estimator.geometry);
      run.segments_raw =
          metrics::AllSegmentErrors(s.samples, metrics::MetricsConfig{}.segment_lengths_m);
      scored->push_back(std::move(s));
      groups->push_back(scenario.mission.trajectory.type);
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

void WritePlots(const ReportOptions& options, const fs::path& out,
                const std::vector<metrics::ReportRun>& runs, const std::vector<ScoredRun>& scored,
                const std::vector<std::string>& groups) {
  PlotRunner plots(options.python, options.scripts_dir);
  const fs::path data = out / "plots" / "data";
  std::error_code error;
  fs::create_directories(data, error);
  if (error) throw std::runtime_error(data.string() + ": cannot create: " + error.message());

  std::vector<metrics::FigureRun> figure_runs;
  for (size_t i = 0; i < scored.size(); ++i) {
    figure_runs.push_back({runs[scored[i].report_index].dir, groups[i], scored[i].samples});
  }
  // the Fig 9/10 run: --plot-run, else the first scored run
  size_t chosen = 0;
  for (size_t i = 0; i < scored.size(); ++i) {
    if (runs[scored[i].report_index].dir == options.plot_run) chosen = i;
  }
  if (!options.plot_run.empty() &&
      (scored.empty() || runs[scored[chosen].report_index].dir != options.plot_run)) {
    std::cerr << "tacsim report: warning: --plot-run " << options.plot_run
              << " is not a scored run; using the first one\n";
    chosen = 0;
  }
  const std::string fig6 = (data / "fig6_segments.csv").string();
  const std::string fig7 = (data / "fig7_stations.csv").string();
  const std::string fig8 = (data / "fig8_body_error.csv").string();
  const std::string fig9 = (data / "fig9_yaw.csv").string();
  const std::string fig10 = (data / "fig10_top_view.csv").string();
  WriteFileAtomic(fig6, metrics::Fig6SegmentsCsv(runs));
  WriteFileAtomic(fig7, metrics::Fig7StationsCsv(figure_runs));
  WriteFileAtomic(fig8, metrics::Fig8BodyErrorCsv(figure_runs));
  std::vector<std::string> fig9_args, fig10_args;
  if (!scored.empty()) {
    const ScoredRun& run = scored[chosen];
    const std::string label = runs[run.report_index].dir;
    WriteFileAtomic(fig9, metrics::Fig9YawCsv(run.loaded.rows, run.loaded.phase));
    WriteFileAtomic(fig10, metrics::Fig10TopViewCsv(run.samples));
    fig9_args = {"--title", label, "--t-contact", Str(1e-6 * run.loaded.phase.t_contact_us)};
    if (run.loaded.phase.t_aligned_us >= 0) {
      fig9_args.push_back("--t-aligned");
      fig9_args.push_back(Str(1e-6 * run.loaded.phase.t_aligned_us));
    }
    fig9_args.push_back("--band-deg");
    fig9_args.push_back(Str(run.loaded.scenario.mission.align_band_deg));
    fig10_args = {"--title",        label,
                  "--wall-x",       Str(run.samples.frame.p_WS.x()),
                  "--wall-y",       Str(run.samples.frame.p_WS.y()),
                  "--wall-yaw-deg", Str(YawOf(run.samples.frame.R_WS) * kRadToDeg)};
  }
  if (options.no_plots) return;
  if (!plots.Available()) {
    std::cerr << "tacsim report: warning: plots skipped: " << plots.error()
              << " (tables and plot data written)\n";
    return;
  }
  const fs::path png = out / "plots";
  struct Job {
    const char* script;
    std::string data;
    const char* png;
    std::vector<std::string> extra;
  };
  std::vector<Job> jobs = {
      {"plot_fig6_track_errors.py", fig6, "fig6_track_errors.png", {}},
      {"plot_fig7_wall_paths.py", fig7, "fig7_wall_paths.png", {}},
      {"plot_fig8_body_error.py", fig8, "fig8_body_error.png", {}},
  };
  if (!scored.empty()) {
    jobs.push_back({"plot_fig9_yaw.py", fig9, "fig9_yaw.png", fig9_args});
    jobs.push_back({"plot_fig10_top_view.py", fig10, "fig10_top_view.png", fig10_args});
  }
  for (const Job& job : jobs) {
    std::vector<std::string> args = {job.data, (png / job.png).string()};
    args.insert(args.end(), job.extra.begin(), job.extra.end());
    if (!plots.Run(job.script, args)) {
      std::cerr << "tacsim report: warning: " << plots.error() << "\n";
    }
  }
}

int Report(const ReportOptions& options) {
  const fs::path out = options.out_dir.empty() ? fs::path(options.dir) : fs::path(options.out_dir);
  std::vector<metrics::ReportRun> runs;
  std::vector<ScoredRun> scored;
  std::vector<std::string> groups;
  try {
    runs = LoadRuns(FindRunFolders(options.dir, "metrics.json"), &scored, &groups);
  } catch (const std::exception& e) {
    std::cerr << "tacsim report: " << e.what() << "\n";
    return 2;
  }
  const std::vector<double> lengths = metrics::MetricsConfig{}.segment_lengths_m;

  // calibrated variant: one global fit on the batch, with the paper's 3-sample median
  bool calibrated = false;
  metrics::CalibrationResult fit, fit_functional;
  if (!options.no_calibration && !scored.empty()) {
    std::vector<metrics::CalibrationRun> calibration_runs;
    for (const ScoredRun& s : scored) {
      calibration_runs.push_back({s.loaded.dir,
                                  s.loaded.rows,
                                  s.loaded.scenario.estimator,
                                  s.loaded.transitions,
                                  s.loaded.phase,
                                  {}});
    }
    metrics::CalibrationOptions calibration;
    calibration.median_window = options.median_window;
    try {
      fit = metrics::Calibrate(calibration_runs, calibration);
      // the functional-window variant: fitted on the segments where the odometry worked
      calibration.functional_only = true;
      fit_functional = metrics::Calibrate(calibration_runs, calibration);
      calibrated = true;
      const auto replay = [&](const ScoredRun& s, const metrics::CalibrationResult& f) {
        estimator::EstimatorParams params = s.loaded.scenario.estimator;
        params.k_scale = f.k_scale;
        params.phi_offset_deg = f.phi_offset_deg;
        params.median_window = options.median_window;
        const std::vector<metrics::LogRow> rows =
            metrics::ReplayEstimator(s.loaded.rows, params, s.loaded.transitions);
        return metrics::AllSegmentErrors(
            metrics::ExtractPhase(rows, s.loaded.phase, params.geometry), lengths);
      };
      for (const ScoredRun& s : scored) {
        runs[s.report_index].segments_calibrated = replay(s, fit);
        runs[s.report_index].segments_calibrated_functional = replay(s, fit_functional);
      }
    } catch (const std::exception& e) {
      std::cerr << "tacsim report: warning: no calibrated variant: " << e.what() << "\n";
    }
  }

  const metrics::Report report = metrics::BuildReport(runs, lengths, calibrated ? &fit : nullptr,
                                                      calibrated ? &fit_functional : nullptr);
  try {
    std::error_code error;
    fs::create_directories(out, error);
    if (error) throw std::runtime_error(out.string() + ": cannot create: " + error.message());
    WriteFileAtomic((out / "summary.md").string(), metrics::ReportMarkdown(report));
    WriteFileAtomic((out / "summary.csv").string(), metrics::ReportCsv(report));
    WriteFileAtomic((out / "summary_track_errors.csv").string(), metrics::TrackErrorsCsv(report));
    WriteFileAtomic((out / "summary.json").string(), metrics::ReportJson(report).dump(2) + "\n");
    WritePlots(options, out, runs, scored, groups);
  } catch (const std::exception& e) {
    std::cerr << "tacsim report: cannot write results: " << e.what() << "\n";
    return 1;
  }
  std::cout << "tacsim report: " << runs.size() << " runs (" << scored.size() << " scored) in "
            << report.scenarios.size() << " scenarios";
  if (calibrated) {
    std::cout << "; calibration k_scale " << fit.k_scale << ", phi_offset_deg "
              << fit.phi_offset_deg;
  }
  std::cout << "\n  results: " << (out / "summary.md").string() << "\n";
  return 0;
}

}  // namespace

void RegisterReportCommand(CLI::App* app) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* cmd = app->add_subcommand(
      "report", "tables (paper Table II layout) and plots (paper Figs. 6-10) of a batch or run");
  cmd->add_option("dir", options->dir, "batch folder (of run folders) or one run folder")
      ->required();
  cmd->add_option("--out", options->out_dir, "output folder (default: the given folder)");
  cmd->add_flag("--no-plots", options->no_plots, "tables and plot data only");
  cmd->add_flag("--no-calibration", options->no_calibration, "skip the calibrated variant");
  cmd->add_option("--median-window", options->median_window,
                  "median window of the calibrated variant (default 3, the paper's)");
  cmd->add_option("--plot-run", options->plot_run,
                  "run folder name for Figs. 9 and 10 (default: the first scored run)");
  cmd->add_option("--python", options->python,
                  "python with matplotlib (default $TACSIM_PYTHON, /usr/bin/python3, python3)");
  cmd->add_option("--scripts", options->scripts_dir,
                  "folder of plot_*.py (default $TACSIM_SCRIPTS_DIR or the source tree's)");
  cmd->callback([options]() { SetExitCode(Report(*options)); });
}

}  // namespace tacsim::app
