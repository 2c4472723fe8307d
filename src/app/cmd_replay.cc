// tacsim replay LOG.csv|BAG --out DIR [--scenario FILE] [--set key=value ...] [--events FILE]
//   [--no-events] [--t-contact S] [--t-end S] [--tb-map x=+Y,z=+X] [--wall-yaw-offset-deg D]
//   [--mapping FILE] [--check-identical] [--force]
// Runs the estimator and the metrics on a recorded sensor log: a tacsim log.csv (detected by its
// header), the real-flight CSV layout of docs/metrics.md or a rosbag2 bag of a flight
// (docs/rosbag.md), the last two through the same flight samples.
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
#include "campaign/run_status.h"
#include "metrics/flight_bag.h"
#include "metrics/flight_csv.h"
#include "metrics/metrics_json.h"
#include "metrics/replay.h"
#include "metrics/run_metrics.h"
#include "metrics/tum.h"
#include "scenario/bag_mapping_file.h"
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
  std::string tb_map;        ///< mouse axes -> O axes; empty = x=+Y,z=+X (a bag: its mapping's)
  std::string mapping_path;  ///< a bag's mapping file; empty = the authors' topics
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

// what the replay reads: the scenario, the sensor log and the flight's phases
struct ReplayInput {
  Scenario scenario;
  std::vector<metrics::LogRow> rows;
  std::vector<metrics::ContactTransition> transitions;
  metrics::PhaseTimes phase;
  std::string layout;       ///< tacsim_log | flight_csv | rosbag2
  std::string events_used;  ///< the events.csv read, empty when none
  std::string events_text;  ///< its text, copied to the output folder
  metrics::FlightBag bag;   ///< a bag's storage and skipped rows (rows moved out)
  std::string mapping;      ///< a bag's mapping: "default" or the mapping file
};

// runs `read`, reporting any failure as bad input (exit status 2)
template <typename F>
auto AsInputError(F read) -> decltype(read()) {
  try {
    return read();
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
}

// --scenario FILE, else the scenario.yaml beside the log
Scenario LoadReplayScenario(const ReplayOptions& options, const fs::path& log_dir) {
  if (!options.scenario_path.empty()) {
    return AsInputError([&] { return LoadScenarioFile(options.scenario_path, options.overrides); });
  }
  return LoadRunScenario(log_dir.empty() ? "." : log_dir.string(), options.overrides, "replay");
}

// a tacsim log.csv, with the phases from --events FILE, else the events.csv beside it, else the log
void ReadTacsimLog(const ReplayOptions& options, const fs::path& log_dir, ReplayInput* in) {
  in->layout = "tacsim_log";
  in->rows = AsInputError([&] { return metrics::ReadLogCsv(options.log_path); });
  std::string events_path = options.events_path;
  if (events_path.empty() && !options.no_events) {
    const fs::path beside = log_dir / "events.csv";
    std::error_code error;
    if (fs::exists(beside, error)) events_path = beside.string();
  }
  if (!events_path.empty()) {
    const std::vector<metrics::EventRecord> events =
        AsInputError([&] { return metrics::ReadEventsCsv(events_path); });
    in->phase = metrics::PhaseTimesFromEvents(events);
    in->transitions = metrics::TransitionsFromEvents(events);
    in->events_used = events_path;
    in->events_text = ReadText(events_path);
  } else {
    in->phase = metrics::PhaseTimesFromLog(in->rows);
    in->transitions = metrics::TransitionsFromLog(in->rows);
  }
}

// the options of a real flight's samples (CSV or bag) from the scenario and the command line
metrics::FlightCsvOptions FlightOptions(const ReplayOptions& options, const Scenario& scenario) {
  const estimator::EstimatorParams& est = scenario.estimator;
  metrics::FlightCsvOptions flight;
  flight.trackball_m_per_count = 3.14159265358979323846 * est.ball_diameter_m / est.counts_per_rev;
  flight.trackball_x13_m_per_count =
      3.14159265358979323846 * est.second_ball_diameter_m / est.second_counts_per_rev;
  flight.t_contact_s = options.t_contact_s;
  flight.t_end_s = options.t_end_s;
  flight.wall_yaw_offset_deg = options.wall_yaw_offset_deg;
  flight.geometry = est.geometry;
  return flight;
}

// a rosbag2 bag of a flight: the mapping file's topics, else the authors'
void ReadBagLog(const ReplayOptions& options, ReplayInput* in) {
  in->layout = "rosbag2";
  metrics::BagMapping mapping =
      options.mapping_path.empty()
          ? metrics::BagMapping{}
          : AsInputError([&] { return LoadBagMappingFile(options.mapping_path); });
  if (!options.tb_map.empty()) mapping.trackball_axes = options.tb_map;  // the command line wins
  in->mapping = mapping.source;
  in->bag = AsInputError([&] {
    return metrics::ReadFlightBag(options.log_path, mapping, FlightOptions(options, in->scenario));
  });
  in->rows = std::move(in->bag.rows);
  in->bag.rows.clear();
  in->phase = metrics::PhaseTimesFromLog(in->rows);
  in->transitions = metrics::TransitionsFromLog(in->rows);
}

// the real-flight CSV layout of docs/metrics.md
void ReadFlightLog(const ReplayOptions& options, ReplayInput* in) {
  in->layout = "flight_csv";
  metrics::FlightCsvOptions flight;
  in->rows = AsInputError([&] {
    flight = FlightOptions(options, in->scenario);
    flight.axis_map =
        metrics::ParseTrackballAxisMap(options.tb_map.empty() ? "x=+Y,z=+X" : options.tb_map);
    return metrics::ReadFlightCsv(options.log_path, flight);
  });
  in->phase = metrics::PhaseTimesFromLog(in->rows);
  in->transitions = metrics::TransitionsFromLog(in->rows);
}

// reads everything the replay needs and prepares the output folder; throws on bad input
ReplayInput LoadReplayInput(const ReplayOptions& options) {
  const fs::path log_dir = fs::path(options.log_path).parent_path();
  ReplayInput in;
  in.scenario = LoadReplayScenario(options, log_dir);
  if (!options.mapping_path.empty() && !metrics::IsBagPath(options.log_path)) {
    throw InputError(options.log_path + ": --mapping is for rosbag2 bags, this is not one");
  }
  if (metrics::IsBagPath(options.log_path)) {
    ReadBagLog(options, &in);
  } else if (const std::vector<std::string> header =
                 AsInputError([&] { return metrics::ReadCsvHeader(options.log_path); });
             metrics::IsLogHeader(header)) {
    ReadTacsimLog(options, log_dir, &in);
  } else if (metrics::IsFlightCsvHeader(header)) {
    ReadFlightLog(options, &in);
  } else {
    throw InputError(options.log_path +
                     ":1: unknown log layout: neither a tacsim log.csv header nor the "
                     "real-flight layout (needs t_s and joint_theta_code_rad, docs/metrics.md)");
  }
  if (options.t_contact_s >= 0.0) in.phase.t_contact_us = std::llround(options.t_contact_s * 1e6);
  if (options.t_end_s >= 0.0) in.phase.t_end_us = std::llround(options.t_end_s * 1e6);
  if (in.phase.t_contact_us < 0) {
    throw InputError(options.log_path +
                     ": no contact in the log (in_contact never 1); give "
                     "--t-contact");
  }
  PrepareRunFolder(options.out_dir, options.force);
  return in;
}

// the estimate replayed from the log, and how it compares with the logged one
struct ReplayResult {
  std::vector<metrics::LogRow> replayed;
  int differing = -1;  ///< rows whose estimate differs from the logged one; -1 = no logged one
  size_t first_difference = 0;
  metrics::RunMetrics metrics;
};

// metrics.json of the replay folder
nlohmann::ordered_json ReplayMetricsJson(const ReplayOptions& options, const ReplayInput& in,
                                         const ReplayResult& result,
                                         const metrics::MetricsConfig& config, double wall_time_s) {
  const std::vector<metrics::LogRow>& replayed = result.replayed;
  const estimator::EstimatorParams& est = in.scenario.estimator;
  const int differing = result.differing;
  nlohmann::ordered_json j;
  const double duration_s =
      replayed.empty() ? 0.0 : 1e-6 * static_cast<double>(replayed.back().t_us);
  j["name"] = in.scenario.name;
  j["seed"] = in.scenario.seed;
  j["status"] = ToString(RunStatus::kOk);
  j["failure"] = nullptr;
  j["sim_time_s"] = duration_s;
  j["wall_time_s"] = wall_time_s;
  j["realtime_factor"] = wall_time_s > 0 ? duration_s / wall_time_s : 0.0;
  j["replay"] = {{"source_log", options.log_path},
                 {"layout", in.layout},
                 {"events", in.events_used.empty() ? nlohmann::ordered_json(nullptr)
                                                   : nlohmann::ordered_json(in.events_used)},
                 {"rows", replayed.size()},
                 {"estimate_identical", differing < 0 ? nlohmann::ordered_json(nullptr)
                                                      : nlohmann::ordered_json(differing == 0)},
                 {"rows_differing", differing < 0 ? nlohmann::ordered_json(nullptr)
                                                  : nlohmann::ordered_json(differing)},
                 {"k_scale", est.k_scale},
                 {"phi_offset_deg", est.phi_offset_deg},
                 {"median_window", est.median_window},
                 {"fusion", est.fusion}};
  if (in.layout == "rosbag2") {
    j["replay"]["bag"] = {{"storage", in.bag.storage_id},
                          {"mapping", in.mapping},
                          {"rows_skipped", in.bag.rows_skipped}};
  }
  metrics::AppendRunMetricsJson(result.metrics, config, &j);
  if (in.layout == "tacsim_log") {  // only tacsim's own logs hold the simulation's truth
    metrics::MetricsConfig physical = config;
    physical.truth = metrics::TruthSource::kPhysical;
    metrics::AppendPhysicalTruthJson(
        metrics::ComputeRunMetrics(replayed, in.phase, est.geometry, physical), &j);
  }
  return j;
}

// log.csv, scenario.yaml, events.csv, the TUM tracks and metrics.json; throws on a write error
void WriteReplayFolder(const ReplayOptions& options, const ReplayInput& in,
                       const ReplayResult& result, const metrics::MetricsConfig& config,
                       double wall_time_s) {
  const fs::path folder(options.out_dir);
  {
    const std::string log_out = (folder / "log.csv").string();
    metrics::WriteLogCsv(result.replayed, log_out + ".tmp");
    fs::rename(log_out + ".tmp", log_out);
  }
  WriteFileAtomic((folder / "scenario.yaml").string(), ScenarioToYaml(in.scenario));
  WriteFileAtomic(
      (folder / "events.csv").string(),
      in.events_text.empty() ? SynthesizedEvents(in.phase, in.transitions) : in.events_text);
  for (const auto& track : metrics::kTumTracks) {
    WriteFileAtomic(
        (folder / track.name).string(),
        metrics::TumText(result.replayed, in.phase, in.scenario.estimator.geometry, track.value));
  }
  WriteFileAtomic((folder / "metrics.json").string(),
                  ReplayMetricsJson(options, in, result, config, wall_time_s).dump(2) + "\n");
}

void PrintReplaySummary(const ReplayOptions& options, const ReplayInput& in,
                        const ReplayResult& result) {
  const metrics::RunMetrics& m = result.metrics;
  std::cout << "tacsim replay: " << options.log_path << " (" << in.layout << ", "
            << result.replayed.size() << " rows)";
  if (result.differing == 0) {
    std::cout << ": estimate reproduced bit-for-bit";
  } else if (result.differing > 0) {
    std::cout << ": estimate differs from the logged one in " << result.differing
              << " rows (first at t = "
              << 1e-6 * static_cast<double>(in.rows[result.first_difference].t_us) << " s)";
  }
  std::cout << "\n  coverage " << m.coverage_pct << " %, yaw error mean " << m.yaw_error_deg.mean
            << " deg, path " << m.path_length_true_m << " m true / " << m.path_length_odom_m
            << " m odometry\n  results: " << options.out_dir << "\n";
}

int Replay(const ReplayOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ReplayInput in;
  try {
    in = LoadReplayInput(options);
  } catch (const std::exception& e) {
    return FailWith("tacsim replay", e);
  }

  std::string warning;
  ReplayResult result;
  try {
    result.replayed =
        metrics::ReplayEstimator(in.rows, in.scenario.estimator, in.transitions, &warning);
  } catch (const std::exception& e) {
    std::cerr << "tacsim replay: " << e.what() << "\n";
    return 2;
  }
  if (!warning.empty()) std::cerr << "tacsim replay: warning: " << warning << "\n";
  if (in.layout == "tacsim_log") {
    result.differing =
        metrics::CountEstimateDifferences(in.rows, result.replayed, &result.first_difference);
  }
  const metrics::MetricsConfig config;
  result.metrics =
      metrics::ComputeRunMetrics(result.replayed, in.phase, in.scenario.estimator.geometry, config);
  if (in.scenario.estimator.fusion == "dual_ball") {
    result.metrics.has_slip_detection = true;
    result.metrics.slip_detection = metrics::ScoreSlipDetection(result.replayed, in.phase);
  }
  const double wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  try {
    WriteReplayFolder(options, in, result, config, wall_time_s);
  } catch (const std::exception& e) {
    std::cerr << "tacsim replay: cannot write results: " << e.what() << "\n";
    return 1;
  }
  PrintReplaySummary(options, in, result);
  if (options.check_identical && result.differing != 0) {
    std::cerr << "tacsim replay: --check-identical: the replayed estimate is not the logged one\n";
    return 1;
  }
  return 0;
}

}  // namespace

void RegisterReplayCommand(CLI::App* app) {
  const auto [cmd, options] = AddCommand<ReplayOptions>(
      app, "replay",
      "run the estimator and the metrics on a recorded sensor log (tacsim log.csv, "
      "the real-flight CSV layout or a rosbag2 bag)",
      Replay);
  cmd->add_option("log", options->log_path,
                  "log.csv, real-flight CSV or rosbag2 bag (folder, .db3 or .mcap)")
      ->required();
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
  cmd->add_option(
      "--tb-map", options->tb_map,
      "real-flight CSV or bag: mouse axes -> O axes (default x=+Y,z=+X, a bag: its mapping's)");
  cmd->add_option("--wall-yaw-offset-deg", options->wall_yaw_offset_deg,
                  "real-flight CSV: rotation about z from the wall body's axes to S [deg]");
  cmd->add_option("--mapping", options->mapping_path,
                  "rosbag2 bag: mapping file of topics to roles (default: the authors' topics)");
  cmd->add_flag("--check-identical", options->check_identical,
                "exit 1 unless the replayed estimate equals the logged one bit-for-bit");
  cmd->add_flag("--force", options->force, "replace an existing output folder");
}

}  // namespace tacsim::app
