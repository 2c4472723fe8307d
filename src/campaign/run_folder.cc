#include "campaign/run_folder.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "campaign/run_status.h"
#include "metrics/metrics_json.h"
#include "metrics/tum.h"
#include "scenario/scenario_io.h"

namespace tacsim::app {
namespace fs = std::filesystem;

void PrepareRunFolder(const std::string& dir, bool overwrite) {
  std::error_code error;
  if (fs::exists(dir, error)) {
    if (!fs::is_directory(dir, error)) {
      throw OutputError(dir + ": cannot create run folder: exists and is not a folder");
    }
    if (!fs::is_empty(dir, error) && !overwrite) {
      throw std::runtime_error(dir +
                               ": run folder exists and is not empty (use --force to replace)");
    }
  }
  fs::create_directories(dir, error);
  if (error) throw OutputError(dir + ": cannot create run folder: " + error.message());
  // a stale metrics.json would make a rerun look complete before it is
  fs::remove(fs::path(dir) / "metrics.json", error);
  // fail now, not after the run, when nothing can be written here (as root, permission bits do
  // not stop us, but a read-only or special file system does)
  const fs::path probe = fs::path(dir) / ".tacsim-write-test";
  std::FILE* file = std::fopen(probe.c_str(), "w");
  if (file == nullptr) {
    throw OutputError(dir + ": cannot write in run folder: " + std::strerror(errno));
  }
  std::fclose(file);
  fs::remove(probe, error);
}

void WriteFileAtomic(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  // the message with errno's text, after removing what was written so far
  const auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw OutputError(path + ": " + what + ": " + reason);
  };
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) fail("cannot write");
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const int write_errno = errno;
  // fclose flushes: a full disk can show up only here
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    if (!written) errno = write_errno;
    fail("write failed");
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary, error);
    throw OutputError(path + ": cannot rename into place: " + error.message());
  }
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

// the phase comes from the events exactly as `tacsim replay` reads them back from events.csv
metrics::PhaseTimes PhaseOf(const sim::RunResult& result) {
  std::vector<metrics::EventRecord> events;
  events.reserve(result.events.size());
  for (const sim::RunEvent& event : result.events) {
    events.push_back({event.t_us, event.type, event.detail});
  }
  return metrics::PhaseTimesFromEvents(events);
}

}  // namespace

metrics::RunMetrics ScoreRun(const sim::RunResult& result, const Scenario& scenario) {
  metrics::RunMetrics m = metrics::ComputeRunMetrics(
      result.log, PhaseOf(result), scenario.estimator.geometry, metrics::MetricsConfig{});
  if (ValueOf(estimator::kFusionModes, scenario.estimator.fusion) ==
      estimator::FusionMode::kDualBall) {
    m.has_slip_detection = true;
    m.slip_detection = metrics::ScoreSlipDetection(result.log, PhaseOf(result));
  }
  return m;
}

void WriteRunFolder(const std::string& dir, const Scenario& scenario, const std::string& model_xml,
                    const sim::RunResult& result, const metrics::RunMetrics& m,
                    double wall_time_s) {
  const fs::path folder(dir);
  WriteFileAtomic((folder / "scenario.yaml").string(), ScenarioToYaml(scenario));
  WriteFileAtomic((folder / "model.xml").string(), model_xml);
  {
    const std::string log_path = (folder / "log.csv").string();
    try {
      metrics::WriteLogCsv(result.log, log_path + ".tmp");
    } catch (const std::exception& e) {
      std::error_code ignored;
      fs::remove(log_path + ".tmp", ignored);
      throw OutputError(e.what());
    }
    std::error_code error;
    fs::rename(log_path + ".tmp", log_path, error);
    if (error) throw OutputError(log_path + ": cannot rename into place: " + error.message());
  }
  WriteFileAtomic((folder / "events.csv").string(), EventsCsv(result));

  const metrics::PhaseTimes phase = PhaseOf(result);
  for (const auto& track : metrics::kTumTracks) {
    WriteFileAtomic((folder / track.name).string(),
                    metrics::TumText(result.log, phase, scenario.estimator.geometry, track.value));
  }

  nlohmann::ordered_json j;
  j["name"] = scenario.name;
  j["seed"] = scenario.seed;
  j["status"] = ToString(result.ok ? RunStatus::kOk : RunStatus::kFailed);
  j["failure"] = result.ok ? nlohmann::ordered_json(nullptr)
                           : nlohmann::ordered_json{{"reason", result.failure},
                                                    {"t_s", result.failure_time_s}};
  j["partial"] = !result.ok;
  j["mission_outcome"] = result.mission_outcome;
  j["mission_complete"] = result.mission_complete;
  j["sim_time_s"] = result.sim_time_s;
  j["wall_time_s"] = wall_time_s;
  j["realtime_factor"] = wall_time_s > 0 ? result.sim_time_s / wall_time_s : 0.0;
  metrics::AppendRunMetricsJson(m, metrics::MetricsConfig{}, &j);
  metrics::MetricsConfig physical;
  physical.truth = metrics::TruthSource::kPhysical;
  metrics::AppendPhysicalTruthJson(
      metrics::ComputeRunMetrics(result.log, phase, scenario.estimator.geometry, physical), &j);
  j["randomization"] = {{"wall_yaw_deg", result.randomization.wall_yaw_deg},
                        {"initial_yaw_deg", result.randomization.initial_yaw_deg},
                        {"friction", result.randomization.friction},
                        {"hinge_rest_deg", result.randomization.hinge_rest_deg}};
  WriteFileAtomic((folder / "metrics.json").string(), j.dump(2) + "\n");
}

}  // namespace tacsim::app
