// tacsim report RUN_DIR|BATCH_DIR [--out DIR] [--no-plots] [--no-calibration] [--plot-run NAME]
//   [--python PATH] [--scripts DIR]
// Tables in the paper's Table II layout (summary.md, summary.csv, summary.json) and the plots of
// paper Figs. 6-10 (PNG, drawn by scripts/plot_*.py); the work is app/report_writer.h.
#include <iostream>

#include "app/commands.h"
#include "app/exit_status.h"
#include "app/report_writer.h"

namespace tacsim::app {
namespace {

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
  cmd->callback([request, no_plots, no_calibration]() {
    ReportRequest r = *request;
    r.plots = !*no_plots;
    r.calibration = !*no_calibration;
    SetExitCode(Report(r));
  });
}

}  // namespace tacsim::app
