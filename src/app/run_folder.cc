#include "app/run_folder.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "metrics/contact_truth.h"
#include "metrics/metrics_json.h"
#include "scenario/scenario_io.h"

namespace tacsim::app {
namespace fs = std::filesystem;

void PrepareRunFolder(const std::string& dir, bool overwrite) {
  std::error_code error;
  if (fs::exists(dir, error)) {
    if (!fs::is_directory(dir, error)) throw std::runtime_error(dir + ": exists and is not a folder");
    if (!fs::is_empty(dir, error) && !overwrite) {
      throw std::runtime_error(dir + ": run folder exists and is not empty (use --force to replace)");
    }
  }
  fs::create_directories(dir, error);
  if (error) throw std::runtime_error(dir + ": cannot create run folder: " + error.message());
  // a stale metrics.json would make a rerun look complete before it is
  fs::remove(fs::path(dir) / "metrics.json", error);
}

void WriteFileAtomic(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write (folder not writable?)");
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(path + ": write failed (disk full?)");
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) throw std::runtime_error(path + ": cannot rename into place: " + error.message());
}

namespace {

std::string EventsCsv(const sim::RunResult& result) {
  std::ostringstream out;
  out << "t_s,type,detail\n";
  for (const sim::RunEvent& event : result.events) {
    char time[32];
    std::snprintf(time, sizeof(time), "%.6f", 1e-6 * event.t_us);
    out << time << ',' << event.type << ',' << event.detail << '\n';
  }
  return out.str();
}

// TUM format: t x y z qx qy qz qw, in S, over the contact phase
std::string Tum(const std::vector<metrics::WallFrameTruth>& truth,
                const std::vector<metrics::LogRow>& rows, size_t first, bool estimate, bool body) {
  std::ostringstream out;
  out.precision(9);
  for (size_t i = 0; i < truth.size(); ++i) {
    const metrics::LogRow& row = rows[first + i];
    Eigen::Vector3d p;
    double yaw;
    if (estimate) {
      p = body ? row.p_SB_est : row.p_SO_est;
      yaw = row.gamma_SB_est_rad;
    } else {
      p = body ? truth[i].p_SB : truth[i].p_SO;
      yaw = truth[i].gamma_SB_rad;
    }
    if (!body) yaw = 0.0;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    out << std::fixed << 1e-6 * row.t_us << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << ' '
        << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  return out.str();
}

}  // namespace

metrics::RunMetrics ScoreRun(const sim::RunResult& result, const Scenario& scenario) {
  // the phase comes from the events exactly as `tacsim replay` reads them back from events.csv
  std::vector<metrics::EventRecord> events;
  events.reserve(result.events.size());
  for (const sim::RunEvent& event : result.events) {
    events.push_back({event.t_us, event.type, event.detail});
  }
  return metrics::ComputeRunMetrics(result.log, metrics::PhaseTimesFromEvents(events),
                                    scenario.estimator.geometry, metrics::MetricsConfig{});
}

void WriteRunFolder(const std::string& dir, const Scenario& scenario, const std::string& model_xml,
                    const sim::RunResult& result, const metrics::RunMetrics& m,
                    double wall_time_s) {
  const fs::path folder(dir);
  WriteFileAtomic((folder / "scenario.yaml").string(), ScenarioToYaml(scenario));
  WriteFileAtomic((folder / "model.xml").string(), model_xml);
  {
    const std::string log_path = (folder / "log.csv").string();
    metrics::WriteLogCsv(result.log, log_path + ".tmp");
    fs::rename(log_path + ".tmp", log_path);
  }
  WriteFileAtomic((folder / "events.csv").string(), EventsCsv(result));

  const std::vector<metrics::WallFrameTruth> truth = metrics::WallFrameTruthFrom(
      result.log, result.t_contact_us, scenario.estimator.geometry);
  const size_t first = metrics::FirstRowAt(result.log, result.t_contact_us);
  WriteFileAtomic((folder / "tcp_true.tum").string(), Tum(truth, result.log, first, false, false));
  WriteFileAtomic((folder / "tcp_est.tum").string(), Tum(truth, result.log, first, true, false));
  WriteFileAtomic((folder / "body_true.tum").string(), Tum(truth, result.log, first, false, true));
  WriteFileAtomic((folder / "body_est.tum").string(), Tum(truth, result.log, first, true, true));

  nlohmann::ordered_json j;
  j["name"] = scenario.name;
  j["seed"] = scenario.seed;
  j["status"] = result.ok ? "ok" : "failed";
  j["failure"] = result.ok ? nlohmann::ordered_json(nullptr)
                           : nlohmann::ordered_json{{"reason", result.failure},
                                                    {"t_s", result.failure_time_s}};
  j["partial"] = !result.ok;
  j["mission_complete"] = result.mission_complete;
  j["sim_time_s"] = result.sim_time_s;
  j["wall_time_s"] = wall_time_s;
  j["realtime_factor"] = wall_time_s > 0 ? result.sim_time_s / wall_time_s : 0.0;
  metrics::AppendRunMetricsJson(m, metrics::MetricsConfig{}, &j);
  j["randomization"] = {{"wall_yaw_deg", result.randomization.wall_yaw_deg},
                        {"initial_yaw_deg", result.randomization.initial_yaw_deg},
                        {"friction", result.randomization.friction},
                        {"hinge_rest_deg", result.randomization.hinge_rest_deg}};
  WriteFileAtomic((folder / "metrics.json").string(), j.dump(2) + "\n");
}

}  // namespace tacsim::app
