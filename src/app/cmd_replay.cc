// tacsim replay LOG.csv --out DIR [--scenario FILE] [--set key=value ...] [--events FILE]
//   [--no-events] [--t-contact S] [--t-end S] [--tb-map x=+Y,z=+X] [--wall-yaw-offset-deg D]
//   [--check-identical] [--force]
// Runs the estimator and the metrics on a recorded sensor log: a tacsim log.csv (detected by its
// header) or the real-flight CSV layout of docs/metrics.md.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands.h"
#include "campaign/exit_status.h"
#include "campaign/run_folder.h"
#include "campaign/run_inputs.h"
#include "metrics/flight_csv.h"
#include "metrics/metrics_json.h"
#include "metrics/replay.h"
#include "metrics/run_metrics.h"
#include "metrics/tum.h"
#include "scenario/scenario_io.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

struct ReplayOptions {
  std::string log_path;
  std::string out_dir;
  std::string scenario_path;
  std::vector<std::string> overrides;
  std::string events_path;
  bool no_events = false;
  double t_contact_s = -1.0;
  double t_end_s = -1.0;
  std::string tb_map = "x=+Y,z=+X";
  double wall_yaw_offset_deg = 0.0;
  bool check_identical = false;
  bool force = false;
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// events.csv of the replay, so the output folder reads back like a run folder
std::string SynthesizedEvents(const metrics::PhaseTimes& phase,
                              const std::vector<metrics::ContactTransition>& transitions) {
  std::vector<metrics::EventRecord> events;
  if (phase.t_contact_us >= 0) events.push_back({phase.t_contact_us, "contact_detected", ""});
  for (size_t i = 0; i < transitions.size(); ++i) {
    if (i == 0 && transitions[i].start) continue;  // the contact_detected above
    events.push_back(
        {transitions[i].t_us, transitions[i].start ? "contact_regained" : "contact_lost", ""});
  }
  if (phase.t_aligned_us >= 0) events.push_back({phase.t_aligned_us, "aligned", ""});
  if (phase.t_end_us >= 0) events.push_back({phase.t_end_us, "trajectory_finished", ""});
  std::stable_sort(events.begin(), events.end(),
                   [](const auto& a, const auto& b) { return a.t_us < b.t_us; });
  std::ostringstream out;
  out << "t_s,type,detail\n";
  for (const metrics::EventRecord& event : events) {
    char time[32];
    std::snprintf(time, sizeof(time), "%.6f", 1e-6 * static_cast<double>(event.t_us));
    out << time << ',' << event.type << ',' << event.detail << '\n';
  }
  return out.str();
}

int Replay(const ReplayOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path log_dir = fs::path(options.log_path).parent_path();
  Scenario scenario;
  std::vector<metrics::LogRow> rows;
  std::vector<metrics::ContactTransition> transitions;
  metrics::PhaseTimes phase;
  std::string layout, events_used, events_text;
  try {
    if (!options.scenario_path.empty()) {
      try {
        scenario = LoadScenarioFile(options.scenario_path, options.overrides);
      } catch (const std::exception& e) {
        throw InputError(e.what());
      }
    } else {
      scenario =
          LoadRunScenario(log_dir.empty() ? "." : log_dir.string(), options.overrides, "replay");
    }
    std::vector<std::string> header;
    try {
      header = metrics::ReadCsvHeader(options.log_path);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    if (metrics::IsLogHeader(header)) {
      layout = "tacsim_log";
      try {
        rows = metrics::ReadLogCsv(options.log_path);
      } catch (const std::exception& e) {
        throw InputError(e.what());
      }
      std::string events_path = options.events_path;
      if (events_path.empty() && !options.no_events) {
        const fs::path beside = log_dir / "events.csv";
        std::error_code error;
        if (fs::exists(beside, error)) events_path = beside.string();
      }
      if (!events_path.empty()) {
        std::vector<metrics::EventRecord> events;
        try {
          events = metrics::ReadEventsCsv(events_path);
        } catch (const std::exception& e) {
          throw InputError(e.what());
        }
        phase = metrics::PhaseTimesFromEvents(events);
        transitions = metrics::TransitionsFromEvents(events);
        events_used = events_path;
        events_text = ReadText(events_path);
      } else {
        phase = metrics::PhaseTimesFromLog(rows);
        transitions = metrics::TransitionsFromLog(rows);
      }
    } else if (metrics::IsFlightCsvHeader(header)) {
      layout = "flight_csv";
      metrics::FlightCsvOptions flight;
      flight.trackball_m_per_count = 3.14159265358979323846 * scenario.estimator.ball_diameter_m /
                                     scenario.estimator.counts_per_rev;
      flight.t_contact_s = options.t_contact_s;
      flight.t_end_s = options.t_end_s;
      flight.wall_yaw_offset_deg = options.wall_yaw_offset_deg;
      flight.geometry = scenario.estimator.geometry;
      try {
        flight.axis_map = metrics::ParseTrackballAxisMap(options.tb_map);
        rows = metrics::ReadFlightCsv(options.log_path, flight);
      } catch (const std::exception& e) {
        throw InputError(e.what());
      }
      phase = metrics::PhaseTimesFromLog(rows);
      transitions = metrics::TransitionsFromLog(rows);
    } else {
      throw InputError(options.log_path +
                       ":1: unknown log layout: neither a tacsim log.csv header nor the "
                       "real-flight layout (needs t_s and joint_theta_code_rad, docs/metrics.md)");
    }
    if (options.t_contact_s >= 0.0) phase.t_contact_us = std::llround(options.t_contact_s * 1e6);
    if (options.t_end_s >= 0.0) phase.t_end_us = std::llround(options.t_end_s * 1e6);
    if (phase.t_contact_us < 0) {
      throw InputError(options.log_path +
                       ": no contact in the log (in_contact never 1); give "
                       "--t-contact");
    }
    PrepareRunFolder(options.out_dir, options.force);
  } catch (const std::exception& e) {
    return FailWith("tacsim replay", e);
  }

  std::string warning;
  std::vector<metrics::LogRow> replayed;
  try {
    replayed = metrics::ReplayEstimator(rows, scenario.estimator, transitions, &warning);
  } catch (const std::exception& e) {
    std::cerr << "tacsim replay: " << e.what() << "\n";
    return 2;
  }
  if (!warning.empty()) std::cerr << "tacsim replay: warning: " << warning << "\n";
  size_t first_difference = 0;
  const int differing = layout == "tacsim_log"
                            ? metrics::CountEstimateDifferences(rows, replayed, &first_difference)
                            : -1;
  const metrics::MetricsConfig config;
  metrics::RunMetrics m =
      metrics::ComputeRunMetrics(replayed, phase, scenario.estimator.geometry, config);
  if (scenario.estimator.fusion == "dual_ball") {
    m.has_slip_detection = true;
    m.slip_detection = metrics::ScoreSlipDetection(replayed, phase);
  }
  const double wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  try {
    const fs::path folder(options.out_dir);
    {
      const std::string log_out = (folder / "log.csv").string();
      metrics::WriteLogCsv(replayed, log_out + ".tmp");
      fs::rename(log_out + ".tmp", log_out);
    }
    WriteFileAtomic((folder / "scenario.yaml").string(), ScenarioToYaml(scenario));
    WriteFileAtomic((folder / "events.csv").string(),
                    events_text.empty() ? SynthesizedEvents(phase, transitions) : events_text);
    for (const metrics::TumTrack track : metrics::kTumTracks) {
      WriteFileAtomic((folder / metrics::TumFileName(track)).string(),
                      metrics::TumText(replayed, phase, scenario.estimator.geometry, track));
    }
    nlohmann::ordered_json j;
    const double duration_s =
        replayed.empty() ? 0.0 : 1e-6 * static_cast<double>(replayed.back().t_us);
    j["name"] = scenario.name;
    j["seed"] = scenario.seed;
    j["status"] = "ok";
    j["failure"] = nullptr;
    j["sim_time_s"] = duration_s;
    j["wall_time_s"] = wall_time_s;
    j["realtime_factor"] = wall_time_s > 0 ? duration_s / wall_time_s : 0.0;
    j["replay"] = {{"source_log", options.log_path},
                   {"layout", layout},
                   {"events", events_used.empty() ? nlohmann::ordered_json(nullptr)
                                                  : nlohmann::ordered_json(events_used)},
                   {"rows", replayed.size()},
                   {"estimate_identical", differing < 0 ? nlohmann::ordered_json(nullptr)
                                                        : nlohmann::ordered_json(differing == 0)},
                   {"rows_differing", differing < 0 ? nlohmann::ordered_json(nullptr)
                                                    : nlohmann::ordered_json(differing)},
                   {"k_scale", scenario.estimator.k_scale},
                   {"phi_offset_deg", scenario.estimator.phi_offset_deg},
                   {"median_window", scenario.estimator.median_window},
                   {"fusion", scenario.estimator.fusion}};
    metrics::AppendRunMetricsJson(m, config, &j);
    if (layout == "tacsim_log") {  // only tacsim's own logs hold the simulation's truth
      metrics::MetricsConfig physical = config;
      physical.truth = metrics::TruthSource::kPhysical;
      metrics::AppendPhysicalTruthJson(
          metrics::ComputeRunMetrics(replayed, phase, scenario.estimator.geometry, physical), &j);
    }
    WriteFileAtomic((folder / "metrics.json").string(), j.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "tacsim replay: cannot write results: " << e.what() << "\n";
    return 1;
  }

  std::cout << "tacsim replay: " << options.log_path << " (" << layout << ", " << replayed.size()
            << " rows)";
  if (differing == 0) {
    std::cout << ": estimate reproduced bit-for-bit";
  } else if (differing > 0) {
    std::cout << ": estimate differs from the logged one in " << differing
              << " rows (first at t = " << 1e-6 * static_cast<double>(rows[first_difference].t_us)
              << " s)";
  }
  std::cout << "\n  coverage " << m.coverage_pct << " %, yaw error mean " << m.yaw_error_deg.mean
            << " deg, path " << m.path_length_true_m << " m true / " << m.path_length_odom_m
            << " m odometry\n  results: " << options.out_dir << "\n";
  if (options.check_identical && differing != 0) {
    std::cerr << "tacsim replay: --check-identical: the replayed estimate is not the logged one\n";
    return 1;
  }
  return 0;
}

}  // namespace

void RegisterReplayCommand(CLI::App* app) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app->add_subcommand(
      "replay",
      "run the estimator and the metrics on a recorded sensor log (tacsim log.csv or "
      "the real-flight CSV layout)");
  cmd->add_option("log", options->log_path, "log.csv or real-flight CSV")->required();
  cmd->add_option("--out", options->out_dir, "output folder")->required();
  cmd->add_option("--scenario", options->scenario_path,
                  "scenario for the estimator parameters (default: scenario.yaml beside the log, "
                  "else the defaults)");
  cmd->add_option("--set", options->overrides, "override key.path=value (YAML value)");
  cmd->add_option("--events", options->events_path,
                  "events.csv for the contact times (default: the one beside the log)");
  cmd->add_flag("--no-events", options->no_events,
                "ignore events.csv: contact transitions from the in_contact column");
  cmd->add_option("--t-contact", options->t_contact_s, "first stable contact t_c [s]");
  cmd->add_option("--t-end", options->t_end_s, "end of the scored phase [s]");
  cmd->add_option("--tb-map", options->tb_map,
                  "real-flight CSV: mouse axes -> O axes (default x=+Y,z=+X)");
  cmd->add_option("--wall-yaw-offset-deg", options->wall_yaw_offset_deg,
                  "real-flight CSV: rotation about z from the wall body's axes to S [deg]");
  cmd->add_flag("--check-identical", options->check_identical,
                "exit 1 unless the replayed estimate equals the logged one bit-for-bit");
  cmd->add_flag("--force", options->force, "replace an existing output folder");
  cmd->callback([options]() { SetExitCode(Replay(*options)); });
}

}  // namespace tacsim::app
