// tacsim export RUN_DIR [--rosbag OUT [--storage sqlite3|mcap]] [--mcap FILE] [--force]
// Writes a simulated run's log.csv as a rosbag2 bag in the authors' layout (docs/rosbag.md), with
// the ground truth on topics of its own, so the flight can be fed to ROS 2 tools; `tacsim replay`
// of the bag reproduces the run's own estimate. --mcap writes the run for Foxglove
// (docs/foxglove.md).
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/run_mcap_export.h"
#include "campaign/exit_status.h"
#include "campaign/run_folder.h"
#include "campaign/run_inputs.h"
#include "metrics/flight_bag_export.h"
#include "metrics/run_log.h"
#include "rosbag/bag_error.h"
#include "rosbag/bag_storage.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

struct ExportOptions {
  std::string run_dir;
  std::string rosbag_out;
  std::string mcap_out;
  std::string storage = rosbag::ToString(rosbag::BagStorage::kSqlite3);
  bool force = false;
};

int ExportBag(const ExportOptions& options) {
  std::vector<metrics::LogRow> rows;
  metrics::FlightCsvOptions flight;
  try {
    if (!IsNameOf(rosbag::kBagStorages, options.storage)) {
      throw InputError("--storage " + options.storage + ": " + JoinNamesOr(rosbag::kBagStorages));
    }
    std::error_code error;
    if (!options.force && fs::exists(options.rosbag_out, error) &&
        !fs::is_empty(options.rosbag_out, error)) {
      throw InputError(options.rosbag_out + ": exists and is not empty (use --force to replace)");
    }
    const Scenario scenario = LoadRunScenario(options.run_dir, {}, "export");
    const estimator::EstimatorParams& est = scenario.estimator;
    flight.trackball_m_per_count =
        3.14159265358979323846 * est.ball_diameter_m / est.counts_per_rev;
    flight.trackball_x13_m_per_count =
        3.14159265358979323846 * est.second_ball_diameter_m / est.second_counts_per_rev;
    flight.geometry = est.geometry;
    const std::string log = (fs::path(options.run_dir) / "log.csv").string();
    try {
      rows = metrics::ReadLogCsv(log);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
  } catch (const std::exception& e) {
    return FailWith("tacsim export", e);
  }
  try {
    std::error_code error;
    if (options.force) fs::remove_all(options.rosbag_out, error);
    metrics::WriteFlightBag(rows, options.rosbag_out, flight, /*truth=*/true, options.storage);
  } catch (const rosbag::BagError& e) {
    std::cerr << "tacsim export: cannot write the bag: " << e.what() << "\n";
    return 1;
  }
  std::cout << "tacsim export: " << options.run_dir << " -> " << options.rosbag_out << " ("
            << rows.size() << " trackball messages, " << options.storage << ")\n";
  return 0;
}

// run.mcap for Foxglove: exit 2 for a bad run folder, 1 when the file cannot be written
int ExportMcap(const ExportOptions& options) {
  std::error_code error;
  if (!options.force && fs::exists(options.mcap_out, error)) {
    std::cerr << "tacsim export: " << options.mcap_out << ": exists (use --force to replace)\n";
    return 2;
  }
  try {
    ExportRunMcap(options.run_dir, options.mcap_out);
  } catch (const rosbag::BagError& e) {
    std::cerr << "tacsim export: cannot write the MCAP file: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    return FailWith("tacsim export", e);
  }
  std::cout << "tacsim export: " << options.run_dir << " -> " << options.mcap_out
            << " (Foxglove MCAP)\n";
  return 0;
}

int Export(const ExportOptions& options) {
  if (options.rosbag_out.empty() && options.mcap_out.empty()) {
    std::cerr << "tacsim export: give --rosbag OUT and/or --mcap FILE\n";
    return 2;
  }
  if (!options.mcap_out.empty()) {
    const int code = ExportMcap(options);
    if (code != 0 || options.rosbag_out.empty()) return code;
  }
  return ExportBag(options);
}

}  // namespace

void RegisterExportCommand(CLI::App* app) {
  const auto [cmd, options] = AddCommand<ExportOptions>(
      app, "export",
      "write a run folder's log as a rosbag2 bag in the authors' layout, or as MCAP for Foxglove",
      Export);
  cmd->add_option("run_dir", options->run_dir, "run folder (log.csv, scenario.yaml)")->required();
  cmd->add_option("--rosbag", options->rosbag_out, "bag folder to create");
  cmd->add_option("--mcap", options->mcap_out,
                  "MCAP file for Foxglove to write (scene, frames, paths, log channels, events)");
  cmd->add_option("--storage", options->storage, "storage of the bag: sqlite3 (default) or mcap");
  cmd->add_flag("--force", options->force, "replace an existing bag folder or MCAP file");
}

}  // namespace tacsim::app
