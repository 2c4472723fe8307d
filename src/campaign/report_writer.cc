#include "campaign/report_writer.h"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "campaign/plot_runner.h"
#include "campaign/plot_session.h"
#include "campaign/report_pages.h"
#include "campaign/run_folder.h"
#include "campaign/run_inputs.h"
#include "campaign/run_status.h"
#include "core/rotation.h"
#include "metrics/replay.h"
#include "metrics/report.h"
#include "metrics/report_figures.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

// a scored run with what the figures and the calibration need
struct ScoredRun {
  size_t report_index = 0;
  LoadedRun loaded;
  metrics::PhaseSamples samples;
  bool physical_truth = false;  ///< metrics.json has physical_truth (a simulated run)
};

// the batch's calibrations, each fitted on all its scored runs
struct BatchFits {
  metrics::CalibrationResult all;         ///< against the motion-capture truth (the paper's)
  metrics::CalibrationResult functional;  ///< the same on the functional windows
  /// fitted and scored against the simulation's truth, when every scored run holds it
  std::optional<metrics::CalibrationResult> physical_truth;
};

std::string Str(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

double JsonNumber(const nlohmann::json& j, const std::string& key, const std::string& file) {
  const nlohmann::json* value = &j;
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
                                         std::vector<std::string>* groups, std::ostream& warnings,
                                         const std::string& who) {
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
    run.mission_outcome = j.value("mission_outcome", std::string());
    if (j.contains("coverage_pct") && j["coverage_pct"].is_number()) {
      run.coverage_pct_recorded = j["coverage_pct"].get<double>();
    }
    const bool contact = j.contains("t_contact_s") && j["t_contact_s"].is_number();
    bool has_scenario = false;
    const Scenario scenario = LoadRunScenario(dir, {}, run.name, &has_scenario);
    if (!has_scenario) {
      warnings << who << ": warning: " << dir
               << " has no scenario.yaml: default estimator parameters, no paper set\n";
    }
    run.paper_set = scenario.paper_set;
    if (!IsOk(status)) {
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
      if (j.contains("slip_detection") && j["slip_detection"].is_object()) {
        const nlohmann::json& slip = j["slip_detection"];
        run.has_slip_detection = true;
        run.slip_detection.truth_speed_mps = slip.value("truth_speed_mps", 0.0);
        run.slip_detection.samples = slip.value("samples", 0);
        run.slip_detection.true_positive = slip.value("true_positive", 0);
        run.slip_detection.false_positive = slip.value("false_positive", 0);
        run.slip_detection.false_negative = slip.value("false_negative", 0);
        run.slip_detection.ball_correct = slip.value("ball_correct", 0);
      }
      ScoredRun s;
      s.report_index = runs.size();
      s.loaded = LoadRunFolder(dir, false);
      s.physical_truth = HasPhysicalTruth(j);
      s.samples = metrics::ExtractPhase(s.loaded.rows, s.loaded.phase,
                                        s.loaded.scenario.estimator.geometry);
      run.segments_raw =
          metrics::AllSegmentErrors(s.samples, metrics::MetricsConfig{}.segment_lengths_m);
      if (s.physical_truth) {  // a replayed external log has no simulation truth to score on
        run.segments_raw_physical =
            metrics::AllSegmentErrors(metrics::ExtractPhase(s.loaded.rows, s.loaded.phase,
                                                            s.loaded.scenario.estimator.geometry,
                                                            metrics::TruthSource::kPhysical),
                                      metrics::MetricsConfig{}.segment_lengths_m);
      }
      scored->push_back(std::move(s));
      groups->push_back(scenario.mission.trajectory.type);
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

// the calibrated variants: one global fit on the batch (the paper's 3-sample median by default),
// replayed into every scored run's segments_calibrated*, and the fit against the contact-point
// truth where every run holds it; false (and a warning) when the mocap fit fails
bool Calibrate(const ReportRequest& request, const std::vector<ScoredRun>& scored,
               std::vector<metrics::ReportRun>* runs, BatchFits* fits, std::ostream& warnings,
               const std::string& who) {
  if (!request.calibration || scored.empty()) return false;
  std::vector<metrics::CalibrationRun> calibration_runs;
  bool physical = true;
  for (const ScoredRun& s : scored) {
    calibration_runs.push_back({s.loaded.dir,
                                s.loaded.rows,
                                s.loaded.scenario.estimator,
                                s.loaded.transitions,
                                s.loaded.phase,
                                {}});
    physical = physical && s.physical_truth;
  }
  metrics::CalibrationOptions calibration;
  calibration.median_window = request.median_window;
  const std::vector<double> lengths = metrics::MetricsConfig{}.segment_lengths_m;
  const auto replay = [&](const ScoredRun& s, const metrics::CalibrationResult& f,
                          metrics::TruthSource truth) {
    estimator::EstimatorParams params = s.loaded.scenario.estimator;
    params.k_scale = f.k_scale;
    params.phi_offset_deg = f.phi_offset_deg;
    params.median_window = request.median_window;
    const std::vector<metrics::LogRow> rows =
        metrics::ReplayEstimator(s.loaded.rows, params, s.loaded.transitions);
    return metrics::AllSegmentErrors(
        metrics::ExtractPhase(rows, s.loaded.phase, params.geometry, truth), lengths);
  };
  try {
    fits->all = metrics::Calibrate(calibration_runs, calibration);
    // the functional-window variant: fitted on the segments where the odometry worked
    calibration.functional_only = true;
    fits->functional = metrics::Calibrate(calibration_runs, calibration);
    for (const ScoredRun& s : scored) {
      (*runs)[s.report_index].segments_calibrated =
          replay(s, fits->all, metrics::TruthSource::kMocap);
      (*runs)[s.report_index].segments_calibrated_functional =
          replay(s, fits->functional, metrics::TruthSource::kMocap);
    }
  } catch (const std::exception& e) {
    warnings << who << ": warning: no calibrated variant: " << e.what() << "\n";
    return false;
  }
  if (!physical) return true;  // replays of the authors' logs: no simulation truth to fit on
  try {
    // the same fit with the motion-capture noise out of the truth: what the odometry itself does
    calibration.functional_only = false;
    calibration.truth = metrics::TruthSource::kPhysical;
    const metrics::CalibrationResult fit = metrics::Calibrate(calibration_runs, calibration);
    for (const ScoredRun& s : scored) {
      (*runs)[s.report_index].segments_calibrated_physical =
          replay(s, fit, metrics::TruthSource::kPhysical);
    }
    fits->physical_truth = fit;
  } catch (const std::exception& e) {
    warnings << who << ": warning: no calibrated physical-truth variant: " << e.what() << "\n";
  }
  return true;
}

// the campaign figures' data (written either way) and the commands that draw them
std::vector<PlotCommand> CampaignFigures(const ReportRequest& request, const fs::path& out,
                                         const std::vector<metrics::ReportRun>& runs,
                                         const std::vector<ScoredRun>& scored,
                                         const std::vector<std::string>& groups,
                                         std::ostream& warnings, const std::string& who) {
  const fs::path data = out / "plots" / "data";
  std::error_code error;
  fs::create_directories(data, error);
  if (error) throw OutputError(data.string() + ": cannot create: " + error.message());

  std::vector<metrics::FigureRun> figure_runs;
  for (size_t i = 0; i < scored.size(); ++i) {
    figure_runs.push_back({runs[scored[i].report_index].dir, groups[i], scored[i].samples});
  }
  // {script, data csv, png, options...}; the data is written here, the png by the script
  const auto job = [&](const char* script, const char* csv, const std::string& text,
                       const char* png) {
    WriteFileAtomic((data / csv).string(), text);
    return PlotCommand{script, (data / csv).string(), (out / "plots" / png).string()};
  };
  std::vector<PlotCommand> jobs = {
      job("plot_fig6_track_errors.py", "fig6_segments.csv", metrics::Fig6SegmentsCsv(runs),
          "fig6_track_errors.png"),
      job("plot_fig7_wall_paths.py", "fig7_stations.csv", metrics::Fig7StationsCsv(figure_runs),
          "fig7_wall_paths.png"),
      job("plot_fig8_body_error.py", "fig8_body_error.csv", metrics::Fig8BodyErrorCsv(figure_runs),
          "fig8_body_error.png"),
      job("plot_feedback_paths.py", "feedback_paths.csv", metrics::FeedbackPathsCsv(figure_runs),
          "feedback_paths.png"),
  };
  // the runs of Figs 7 and 8 (path lengths, contact), read beside their data by the scripts
  WriteFileAtomic((data / "figure_runs.csv").string(), metrics::FigureRunsCsv(figure_runs));
  if (scored.empty()) return jobs;
  // the Fig 9/10 run: plot_run, else the first scored run
  size_t chosen = 0;
  for (size_t i = 0; i < scored.size(); ++i) {
    if (runs[scored[i].report_index].dir == request.plot_run) chosen = i;
  }
  if (!request.plot_run.empty() && runs[scored[chosen].report_index].dir != request.plot_run) {
    warnings << who << ": warning: --plot-run " << request.plot_run
             << " is not a scored run; using the first one\n";
    chosen = 0;
  }
  const ScoredRun& run = scored[chosen];
  const std::string label = runs[run.report_index].dir;
  PlotCommand fig9 = job("plot_fig9_yaw.py", "fig9_yaw.csv",
                         metrics::Fig9YawCsv(run.loaded.rows, run.loaded.phase, 5.0,
                                             EncoderFailures(run.loaded.scenario)),
                         "fig9_yaw.png");
  fig9.insert(fig9.end(),
              {"--title", label, "--t-contact", Str(1e-6 * run.loaded.phase.t_contact_us)});
  if (run.loaded.phase.t_aligned_us >= 0) {
    fig9.insert(fig9.end(), {"--t-aligned", Str(1e-6 * run.loaded.phase.t_aligned_us)});
  }
  fig9.insert(fig9.end(), {"--band-deg", Str(run.loaded.scenario.mission.align_band_deg)});
  const fs::path events = fs::path(run.loaded.dir) / "events.csv";
  if (fs::exists(events, error)) {  // the fault windows, marked on the time axes
    fig9.insert(fig9.end(), {"--events", events.string()});
  }
  PlotCommand fig10 = job("plot_fig10_top_view.py", "fig10_top_view.csv",
                          metrics::Fig10TopViewCsv(run.samples), "fig10_top_view.png");
  fig10.insert(fig10.end(), {"--title", label, "--wall-x", Str(run.samples.frame.p_WS.x()),
                             "--wall-y", Str(run.samples.frame.p_WS.y()), "--wall-yaw-deg",
                             Str(YawOf(run.samples.frame.R_WS) * kRadToDeg)});
  jobs.push_back(std::move(fig9));
  jobs.push_back(std::move(fig10));
  return jobs;
}

// the folder of a run's page and figures: the run folder itself, or its name under --out
fs::path PageDir(const ReportRequest& request, const fs::path& out, const std::string& run_dir) {
  if (request.out_dir.empty()) return run_dir;
  return fs::equivalent(run_dir, request.dir) ? out : out / fs::path(run_dir).filename();
}

// the per-run figures of every run whose log reads (a failed or contact-less run too: its
// timeline is what shows why): each run's data written and its command handed to the session
// before the next run's, so the drawing starts with the first
void SubmitRunFigures(const ReportRequest& request, const fs::path& out,
                      const std::vector<std::string>& dirs,
                      const std::vector<metrics::ReportRun>& runs,
                      const std::vector<ScoredRun>& scored, PlotSession* session,
                      std::ostream& warnings, const std::string& who) {
  if (!session->started()) return;
  if (request.progress != nullptr) {
    *request.progress << who << ": drawing the figures and pages of " << runs.size()
                      << (runs.size() == 1 ? " run" : " runs") << " into " << out.string() << "\n";
  }
  std::vector<const ScoredRun*> by_run(runs.size(), nullptr);
  for (const ScoredRun& s : scored) by_run[s.report_index] = &s;
  for (size_t i = 0; i < runs.size() && i < dirs.size(); ++i) {
    const std::string page = PageDir(request, out, dirs[i]).string();
    if (by_run[i] != nullptr) {
      session->Submit(
          RunFigureCommand(by_run[i]->loaded, by_run[i]->samples, runs[i].segments_raw, page));
      continue;
    }
    LoadedRun loaded;
    try {
      loaded = LoadRunFolder(dirs[i], false);
    } catch (const std::exception& e) {  // a run that died before its log: its page says so
      warnings << who << ": warning: no figures of " << dirs[i] << ": " << e.what() << "\n";
      continue;
    }
    const metrics::PhaseSamples samples =
        metrics::ExtractPhase(loaded.rows, loaded.phase, loaded.scenario.estimator.geometry);
    session->Submit(RunFigureCommand(loaded, samples, {}, page));
  }
}

// with --plots, before the runs are read: the plotting interpreter, whose imports then overlap
// the reading; not started (a warning says why) when python or the scripts are missing
void StartPlotting(const ReportRequest& request, PlotSession* session, std::ostream& warnings,
                   const std::string& who) {
  if (!request.plots || session->started()) return;
  if (!StartReportPlotting(request, session)) {
    warnings << who << ": warning: plots skipped: " << session->error()
             << " (tables and plot data written)\n";
  }
}

// the campaign figures' data, and with a started session their PNGs and the report pages;
// returns the PNG folder, empty when none were drawn
std::string FinishFigures(const ReportRequest& request, const fs::path& out,
                          const std::vector<std::string>& dirs,
                          const std::vector<metrics::ReportRun>& runs,
                          const std::vector<ScoredRun>& scored,
                          const std::vector<std::string>& groups, PlotSession* session,
                          std::ostream& warnings, const std::string& who) {
  const std::vector<PlotCommand> commands =
      CampaignFigures(request, out, runs, scored, groups, warnings, who);
  if (!session->started()) return {};
  for (const PlotCommand& command : commands) session->Submit(command);
  const bool single = dirs.size() == 1 && fs::equivalent(dirs[0], request.dir);
  session->Submit(ReportHtmlCommand(single ? "run" : "batch", out.string(), request.dir));
  if (session->Finish()) return (out / "plots").string();
  if (session->unavailable()) {
    warnings << who << ": warning: plots skipped: " << session->error()
             << " (tables and plot data written)\n";
    return {};
  }
  warnings << who << ": warning: " << session->error() << "\n";
  return (out / "plots").string();
}

}  // namespace

bool StartReportPlotting(const ReportRequest& request, PlotSession* session) {
  if (!request.plots) return false;
  PlotRunner plots(request.python, request.scripts_dir);
  return session->Start(plots, {request.plot_jobs, request.progress != nullptr});
}

ReportResult WriteReport(const ReportRequest& request, std::ostream& warnings,
                         const std::string& who) {
  const fs::path out = request.out_dir.empty() ? fs::path(request.dir) : fs::path(request.out_dir);
  std::vector<metrics::ReportRun> runs;
  std::vector<ScoredRun> scored;
  std::vector<std::string> groups;
  std::vector<std::string> dirs;
  // the runs' figures are drawn while the rest of the report is computed
  PlotSession own_session;
  PlotSession& figures = request.session != nullptr ? *request.session : own_session;
  StartPlotting(request, &figures, warnings, who);
  try {
    dirs = FindRunFolders(request.dir, "metrics.json");
    runs = LoadRuns(dirs, &scored, &groups, warnings, who);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(e.what());  // anything unreadable in a run folder is bad input
  }
  try {
    SubmitRunFigures(request, out, dirs, runs, scored, &figures, warnings, who);
  } catch (const std::exception& e) {
    throw OutputError(e.what());
  }
  ReportResult result;
  BatchFits fits;
  result.calibrated = Calibrate(request, scored, &runs, &fits, warnings, who);
  result.fit = fits.all;
  const metrics::Report report = metrics::BuildReport(
      runs, metrics::MetricsConfig{}.segment_lengths_m, result.calibrated ? &fits.all : nullptr,
      result.calibrated ? &fits.functional : nullptr,
      result.calibrated && fits.physical_truth ? &*fits.physical_truth : nullptr);
  try {
    std::error_code error;
    fs::create_directories(out, error);
    if (error) throw OutputError(out.string() + ": cannot create: " + error.message());
    result.markdown = metrics::ReportMarkdown(report);
    result.json = metrics::ReportJson(report);
    if (request.amend) request.amend(&result.markdown, &result.json);
    result.summary_md_path = (out / "summary.md").string();
    WriteFileAtomic(result.summary_md_path, result.markdown);
    WriteFileAtomic((out / "summary.csv").string(), metrics::ReportCsv(report));
    WriteFileAtomic((out / "summary_track_errors.csv").string(), metrics::TrackErrorsCsv(report));
    WriteFileAtomic((out / "summary.json").string(), result.json.dump(2) + "\n");
    result.figures_dir =
        FinishFigures(request, out, dirs, runs, scored, groups, &figures, warnings, who);
  } catch (const OutputError&) {
    throw;
  } catch (const std::exception& e) {
    throw OutputError(e.what());
  }
  result.runs = runs.size();
  result.scored = scored.size();
  result.scenarios = report.scenarios.size();
  return result;
}

}  // namespace tacsim::app
