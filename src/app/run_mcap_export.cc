#include "app/run_mcap_export.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "campaign/run_inputs.h"
#include "faults/fault_type.h"
#include "metrics/run_mcap.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  return fields;
}

// log.csv's header and data lines (ReadLogCsv has checked the layout already)
void ReadLogTable(const std::string& path, metrics::RunMcapInput* input) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty");
  input->columns = SplitCsv(line);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) input->lines.push_back(line);
  }
  if (input->lines.size() != input->rows.size()) {
    throw InputError(path + ": " + std::to_string(input->lines.size()) + " data lines for " +
                     std::to_string(input->rows.size()) + " rows");
  }
}

metrics::RunSceneGeometry SceneOf(const Scenario& scenario) {
  metrics::RunSceneGeometry scene;
  scene.outline = MakeVehicleOutline(scenario.vehicle.rotor_arm_m, scenario.vehicle.leg_height_m);
  scene.ee = scenario.estimator.geometry;  // the model is built from it (sim/simulation.cc)
  scene.ball_radius_m[0] = scenario.sensors.trackball.ball_diameter_m / 2;
  scene.ball_radius_m[1] = scenario.sensors.trackball.second_ball_diameter_m / 2;
  scene.wall_width_m = scenario.wall.width_m;
  scene.wall_height_m = scenario.wall.height_m;
  return scene;
}

}  // namespace

void ExportRunMcap(const std::string& run_dir, const std::string& out_file) {
  LoadedRun run = LoadRunFolder(run_dir, /*with_metrics=*/false);
  metrics::RunMcapInput input;
  input.rows = std::move(run.rows);
  input.phase = run.phase;
  input.scene = SceneOf(run.scenario);
  for (size_t i = 0; i < run.scenario.faults.size() && i < 32; ++i) {
    if (faults::ParseFaultType(run.scenario.faults[i].type) == faults::FaultType::kMocapDropout) {
      input.mocap_dropout_flags |= 1u << i;
    }
  }
  ReadLogTable((fs::path(run_dir) / "log.csv").string(), &input);
  const fs::path events = fs::path(run_dir) / "events.csv";
  std::error_code error;
  if (fs::exists(events, error)) {
    try {
      input.events = metrics::ReadEventsCsv(events.string());
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
  }
  metrics::WriteRunMcap(input, out_file);
}

}  // namespace tacsim::app
