#include "campaign/run_outcome.h"

#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "campaign/exit_status.h"
#include "campaign/run_folder.h"
#include "campaign/run_inputs.h"
#include "campaign/run_status.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

constexpr const char* kFailureFile = "run_failure.json";

std::deque<std::string> LogTail(const std::string& log_path, size_t lines) {
  std::deque<std::string> tail;
  std::ifstream in(log_path);
  std::string line;
  while (std::getline(in, line)) {
    tail.push_back(line);
    if (tail.size() > lines) tail.pop_front();
  }
  return tail;
}

}  // namespace

bool RunComplete(const std::string& run_dir) {
  std::error_code error;
  return fs::exists(fs::path(run_dir) / "metrics.json", error);
}

RunOutcome ReadCompleteRun(const std::string& run_dir) {
  const nlohmann::json j = LoadMetricsJson(run_dir);
  RunOutcome outcome;
  outcome.dir = fs::path(run_dir).filename().string();
  outcome.complete = true;
  outcome.status = j.value("status", std::string("?"));
  outcome.ok = IsOk(outcome.status);
  outcome.mission_outcome = j.value("mission_outcome", std::string());
  if (!outcome.ok) {
    outcome.reason = "status " + outcome.status;
    if (j.contains("failure") && j["failure"].is_object()) {
      outcome.reason += ": " + j["failure"].value("reason", std::string());
    }
  }
  if (j.contains("wall_time_s") && j["wall_time_s"].is_number()) {
    outcome.wall_time_s = j["wall_time_s"].get<double>();
  }
  if (j.contains("yaw_error_deg") && j["yaw_error_deg"].is_object() &&
      j["yaw_error_deg"].contains("mean") && j["yaw_error_deg"]["mean"].is_number()) {
    outcome.yaw_error_mean_deg = j["yaw_error_deg"]["mean"].get<double>();
  }
  if (j.contains("coverage_pct") && j["coverage_pct"].is_number()) {
    outcome.coverage_pct = j["coverage_pct"].get<double>();
  }
  return outcome;
}

std::optional<RunOutcome> ReadFailureRecord(const std::string& run_dir) {
  std::ifstream in(fs::path(run_dir) / kFailureFile);
  if (!in) return std::nullopt;
  RunOutcome outcome;
  outcome.dir = fs::path(run_dir).filename().string();
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    outcome.status = j.value("status", std::string(ToString(RunStatus::kCrashed)));
    outcome.reason = j.at("failure").value("reason", std::string());
    outcome.wall_time_s = j.value("wall_time_s", 0.0);
  } catch (const std::exception& e) {
    outcome.status = ToString(RunStatus::kCrashed);
    outcome.reason = std::string("malformed ") + kFailureFile + ": " + e.what();
  }
  return outcome;
}

RunOutcome FinishRun(const PlannedRun& run, const std::string& run_dir, const std::string& log_path,
                     const ChildResult& child) {
  if (RunComplete(run_dir)) {
    RunOutcome outcome = ReadCompleteRun(run_dir);
    outcome.wall_time_s = child.wall_time_s;
    outcome.cpu_time_s = child.cpu_time_s;
    // a complete folder from a process that still failed is no success; exit status 4 is the
    // run's own verdict on its mission, which metrics.json already holds
    const bool mission_verdict = child.signal == 0 && child.exit_code == kExitMissionIncomplete &&
                                 !outcome.MissionCompleted();
    if (outcome.ok && !mission_verdict && (child.signal != 0 || child.exit_code != 0)) {
      outcome.ok = false;
      outcome.reason = child.signal != 0 ? "killed by signal " + std::to_string(child.signal)
                                         : "exit status " + std::to_string(child.exit_code);
    }
    return outcome;
  }
  RunOutcome outcome;
  outcome.dir = run.dir;
  outcome.wall_time_s = child.wall_time_s;
  outcome.cpu_time_s = child.cpu_time_s;
  const std::deque<std::string> tail = LogTail(log_path, 20);
  if (child.signal != 0) {
    outcome.status = ToString(RunStatus::kCrashed);
    outcome.reason =
        "killed by signal " + std::to_string(child.signal) + " (" + strsignal(child.signal) + ")";
  } else {
    outcome.status = ToString(RunStatus::kNoMetrics);
    outcome.reason = "exit status " + std::to_string(child.exit_code) + " without metrics.json";
    if (!tail.empty()) outcome.reason += ": " + tail.back();
  }
  nlohmann::ordered_json j;
  j["name"] = run.name;
  j["seed"] = run.seed;
  j["status"] = outcome.status;
  j["failure"] = {{"reason", outcome.reason},
                  {"exit_code", child.signal != 0 ? nlohmann::ordered_json(nullptr)
                                                  : nlohmann::ordered_json(child.exit_code)},
                  {"signal", child.signal != 0 ? nlohmann::ordered_json(child.signal)
                                               : nlohmann::ordered_json(nullptr)}};
  j["scenario_file"] = run.scenario_file;
  j["wall_time_s"] = child.wall_time_s;
  j["log"] = fs::path(log_path).filename().string();
  j["log_tail"] = std::vector<std::string>(tail.begin(), tail.end());
  std::error_code error;
  fs::create_directories(run_dir, error);
  WriteFileAtomic((fs::path(run_dir) / kFailureFile).string(), j.dump(2) + "\n");
  return outcome;
}

}  // namespace tacsim::app
