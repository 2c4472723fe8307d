// tacsim report RUN_DIR|BATCH_DIR|SWEEP_DIR [--out DIR] [--metric M] [--no-plots]
//   [--no-calibration] [--plot-run NAME] [--python PATH] [--scripts DIR]
// Tables in the paper's Table II layout (summary.md, summary.csv, summary.json) and the plots of
// paper Figs. 6-10 (PNG, drawn by scripts/plot_*.py); the work is campaign/report_writer.h. A sweep
// folder gets its sweep.csv, sweep.md and map instead (campaign/sweep_results.h).
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "campaign/exit_status.h"
#include "campaign/report_writer.h"
#include "campaign/sweep_results.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

// a sweep folder (batch.json with a sweep): sweep.csv, sweep.md and the figure, rebuilt
int ReportSweep(const ReportRequest& request, const std::string& metric) {
  try {
    const BatchManifest manifest = LoadManifest(request.dir);
    const std::string out = request.out_dir.empty() ? request.dir : request.out_dir;
    const SweepWritten written =
        WriteSweepResults(out, manifest, CollectSweepOutcomes(request.dir, manifest), metric,
                          request.plots, std::cerr);
    std::cout << "tacsim report: sweep " << manifest.sweep->name << ", " << written.tables.points
              << " points\n  results: " << (fs::path(out) / "sweep.csv").string() << "\n";
    if (!written.figure.empty()) std::cout << "  figure: " << written.figure << "\n";
    return 0;
  } catch (const std::exception& e) {
    return FailWith("tacsim report", e);
  }
}

bool IsSweepFolder(const std::string& dir) {
  std::error_code error;
  if (!fs::exists(fs::path(dir) / "batch.json", error)) return false;
  try {
    return LoadManifest(dir).sweep.has_value();
  } catch (const std::exception&) {
    return false;
  }
}

int Report(const ReportRequest& request) {
  ReportResult result;
  try {
    result = WriteReport(request, std::cerr);
  } catch (const std::exception& e) {
    const int code = ExitCodeFor(e);
    std::cerr << "tacsim report: " << (code == 1 ? "cannot write results: " : "") << e.what()
              << "\n";
    return code;
  }
  std::cout << "tacsim report: " << result.runs << " runs (" << result.scored << " scored) in "
            << result.scenarios << " scenarios";
  if (result.calibrated) {
    std::cout << "; calibration k_scale " << result.fit.k_scale << ", phi_offset_deg "
              << result.fit.phi_offset_deg;
  }
  std::cout << "\n  results: " << result.summary_md_path << "\n";
  if (!result.figures_dir.empty()) std::cout << "  figures: " << result.figures_dir << "\n";
  return 0;
}

}  // namespace

void RegisterReportCommand(CLI::App* app) {
  auto request = std::make_shared<ReportRequest>();
  auto no_plots = std::make_shared<bool>(false);
  auto no_calibration = std::make_shared<bool>(false);
  auto metric = std::make_shared<std::string>();
  CLI::App* cmd = app->add_subcommand(
      "report", "tables (paper Table II layout) and plots (paper Figs. 6-10) of a batch or run");
  cmd->add_option("dir", request->dir, "batch folder (of run folders) or one run folder")
      ->required();
  cmd->add_option("--out", request->out_dir, "output folder (default: the given folder)");
  cmd->add_flag("--no-plots", *no_plots, "tables and plot data only");
  cmd->add_flag("--no-calibration", *no_calibration, "skip the calibrated variant");
  cmd->add_option("--median-window", request->median_window,
                  "median window of the calibrated variant (default 3, the paper's)");
  cmd->add_option("--plot-run", request->plot_run,
                  "run folder name for Figs. 9 and 10 (default: the first scored run)");
  cmd->add_option("--python", request->python,
                  "python with matplotlib (default $TACSIM_PYTHON, /usr/bin/python3, python3)");
  cmd->add_option("--scripts", request->scripts_dir,
                  "folder of plot_*.py (default $TACSIM_SCRIPTS_DIR, else share/tacsim/scripts "
                  "next to the binary)");
  cmd->add_option("-j,--jobs", request->plot_jobs,
                  "processes drawing the figures (default: one per core)");
  cmd->add_option("--metric", *metric,
                  "sweep folder: metric of the figure (default: the sweep's, else coverage_pct)");
  cmd->callback([request, no_plots, no_calibration, metric]() {
    ReportRequest r = *request;
    r.plots = !*no_plots;
    if (IsSweepFolder(r.dir)) return SetExitCode(ReportSweep(r, *metric));
    r.calibration = !*no_calibration;
    SetExitCode(Report(r));
  });
}

}  // namespace tacsim::app
