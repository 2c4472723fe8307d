// tacsim calibrate RUN_DIR|BATCH_DIR ... [--json] [--median-window N] [--functional]
//                  [--truth mocap|physical] [--set key=value ...]
// Fits estimator.k_scale and estimator.phi_offset_deg as the paper did (section VI-B) by
// re-running the estimator on each run's log.csv.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "campaign/run_inputs.h"
#include "campaign/run_status.h"
#include "metrics/calibration.h"

namespace tacsim::app {
namespace {

struct CalibrateOptions {
  std::vector<std::string> dirs;
  bool json = false;
  int median_window = 0;
  bool functional = false;
  std::string truth = "mocap";  ///< mocap (the paper's) | physical (simulated runs only)
  std::vector<std::string> overrides;
};

int Calibrate(const CalibrateOptions& options) {
  std::vector<metrics::CalibrationRun> runs;
  const bool physical = options.truth == "physical";
  try {
    for (const std::string& dir : options.dirs) {
      for (const std::string& run_dir : FindRunFolders(dir, "log.csv")) {
        LoadedRun loaded = LoadRunFolder(run_dir, false, options.overrides);
        std::error_code error;
        const bool has_metrics =
            std::filesystem::exists(std::filesystem::path(run_dir) / "metrics.json", error);
        if (physical && !has_metrics) {
          throw InputError(run_dir +
                           ": no metrics.json, so no physical truth (--truth physical "
                           "needs tacsim's own run folders)");
        }
        if (has_metrics) {
          const nlohmann::json metrics = LoadMetricsJson(run_dir);
          const std::string status = metrics.value("status", std::string(ToString(RunStatus::kOk)));
          if (!IsOk(status)) {
            std::cerr << "tacsim calibrate: warning: " << run_dir << " has status " << status
                      << ": skipped\n";
            continue;
          }
          if (physical && !HasPhysicalTruth(metrics)) {
            throw InputError(run_dir +
                             "/metrics.json: no physical_truth (a replay of an external "
                             "log has no simulation truth; use --truth mocap)");
          }
        }
        if (!loaded.has_scenario_file) {
          std::cerr << "tacsim calibrate: warning: " << run_dir
                    << " has no scenario.yaml: default estimator parameters assumed\n";
        }
        if (loaded.phase.t_contact_us < 0) {
          std::cerr << "tacsim calibrate: warning: " << run_dir << " never made contact: skipped\n";
          continue;
        }
        metrics::CalibrationRun run;
        run.name = run_dir;
        run.rows = std::move(loaded.rows);
        run.params = loaded.scenario.estimator;
        run.transitions = std::move(loaded.transitions);
        run.phase = loaded.phase;
        runs.push_back(std::move(run));
      }
    }
    if (runs.empty()) throw InputError("no run with contact to calibrate on");
  } catch (const std::exception& e) {
    std::cerr << "tacsim calibrate: " << e.what() << "\n";
    return 2;
  }
  metrics::CalibrationOptions calibration;
  calibration.median_window = options.median_window;
  calibration.functional_only = options.functional;
  calibration.truth = physical ? metrics::TruthSource::kPhysical : metrics::TruthSource::kMocap;
  metrics::CalibrationResult fit;
  try {
    fit = metrics::Calibrate(runs, calibration);
  } catch (const std::exception& e) {
    std::cerr << "tacsim calibrate: " << e.what() << "\n";
    return 2;
  }
  if (fit.k_scale_at_bound || fit.phi_offset_at_bound) {
    std::cerr << "tacsim calibrate: warning: the fit of "
              << (fit.k_scale_at_bound ? "k_scale" : "phi_offset_deg")
              << " sits at the end of its search range: no value zeroes the median error; the "
                 "runs are far from calibrated operation (check coverage and contact)\n";
  }
  if (options.json) {
    nlohmann::ordered_json j;
    j["k_scale"] = fit.k_scale;
    j["phi_offset_deg"] = fit.phi_offset_deg;
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << std::setprecision(6) << "tacsim calibrate: " << runs.size() << " runs, "
            << fit.segments << (options.functional ? " functional" : "")
            << " segments (all lengths pooled), median window " << fit.median_window
            << (physical ? ", against the contact-point truth" : "") << "\n"
            << "  k_scale        = " << fit.k_scale << "   (median on-track error "
            << fit.on_track_median_before_pct << " % -> " << fit.on_track_median_after_pct
            << " %)\n"
            << "  phi_offset_deg = " << fit.phi_offset_deg << "   (median off-track error "
            << fit.off_track_median_before_pct << " % -> " << fit.off_track_median_after_pct
            << " %)\n"
            << "  scenario: estimator: {k_scale: " << fit.k_scale
            << ", phi_offset_deg: " << fit.phi_offset_deg << "}\n";
  return 0;
}

}  // namespace

void RegisterCalibrateCommand(CLI::App* app) {
  const auto [cmd, options] = AddCommand<CalibrateOptions>(
      app, "calibrate",
      "fit estimator.k_scale and estimator.phi_offset_deg on run logs (paper VI-B)", Calibrate);
  cmd->add_option("runs", options->dirs, "run folders or batch folders")->required();
  cmd->add_flag("--json", options->json,
                "print only {\"k_scale\": ..., \"phi_offset_deg\": ...} (absolute values)");
  cmd->add_option("--median-window", options->median_window,
                  "median window of the fit (default: each run's own estimator.median_window)");
  cmd->add_flag("--functional", options->functional,
                "fit on the segments where the odometry was functional only (coverage windows)");
  cmd->add_option("--truth", options->truth,
                  "what the errors are scored against: mocap (the paper's, default) or physical "
                  "(the simulation's contact-point truth, tacsim run folders only)")
      ->check(CLI::IsMember({"mocap", "physical"}));
  cmd->add_option(
      "--set", options->overrides,
      "override key.path=value in every run's scenario (e.g. estimator.median_window=3)");
}

}  // namespace tacsim::app
