// tacsim bench [--json] [--scenario FILE] [--steps N]: the full SIL loop against a bare mj_step
// loop on the same compiled model, in the same process, both in contact with the wall.
#include <sys/resource.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "scenario/scenario_io.h"
#include "sim/bare_step_timer.h"
#include "sim/simulation.h"

namespace tacsim::app {
namespace {

struct BenchOptions {
  std::string scenario_path;
  int64_t steps = 20000;
  bool json = false;
};

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int RunBench(const BenchOptions& options) {
  Scenario scenario;
  try {
    scenario = options.scenario_path.empty()
                   ? LoadScenarioString(
                         "name: bench\nduration_s: 600\n"
                         "mission: {trajectory: {type: line, length_m: 4.0, speed_mps: 0.1}}\n"
                         "wall: {width_m: 12}\n",
                         "bench")
                   : LoadScenarioFile(options.scenario_path);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  sim::Simulation simulation(scenario);
  // fly until the path runs, so both loops are measured in contact
  while (simulation.Step() && simulation.mission_output().state != control::MissionState::kFollow) {
  }
  if (simulation.mission_output().state != control::MissionState::kFollow) {
    std::cerr << "tacsim bench: the mission never reached FOLLOW\n";
    return 1;
  }
  // first pass: the full loop, recording the rotor commands it applies
  sim::BareStepTimer bare(simulation.plant().world(), options.steps);
  int64_t full_steps = 0;
  const auto full_start = std::chrono::steady_clock::now();
  for (; full_steps < options.steps && simulation.Step(); ++full_steps) {
  }
  const double full_s = Seconds(full_start);
  const bool in_contact = simulation.plant().truth().ball[0].in_contact;
  // the recording is outside the timed pass (it would bill the bare loop's bookkeeping to the
  // full loop): replay the same stretch to record, untimed
  {
    sim::Simulation replay(scenario);
    while (replay.Step() && replay.mission_output().state != control::MissionState::kFollow) {
    }
    for (int64_t i = 0; i < full_steps && replay.Step(); ++i) bare.Record(replay.plant().world());
  }
  const double bare_s = bare.Replay();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double steps_per_s = full_steps / full_s;
  const double bare_steps_per_s = full_steps / bare_s;
  const double dt_s = 1.0 / scenario.physics.rate_hz;
  nlohmann::ordered_json j;
  j["steps"] = full_steps;
  j["physics_rate_hz"] = scenario.physics.rate_hz;
  j["steps_per_s"] = steps_per_s;
  j["bare_steps_per_s"] = bare_steps_per_s;
  j["ratio"] = steps_per_s / bare_steps_per_s;
  j["realtime_factor"] = steps_per_s * dt_s;
  j["bare_realtime_factor"] = bare_steps_per_s * dt_s;
  j["peak_rss_mb"] = usage.ru_maxrss / 1024.0;
  j["in_contact_at_end"] = in_contact;
  if (options.json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "full SIL loop: " << steps_per_s << " steps/s (" << steps_per_s * dt_s
              << "x real time)\nbare mj_step: " << bare_steps_per_s << " steps/s\nratio "
              << steps_per_s / bare_steps_per_s << ", peak RSS " << usage.ru_maxrss / 1024.0
              << " MB\n";
  }
  return 0;
}

}  // namespace

void RegisterBenchCommand(CLI::App* app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* bench =
      app->add_subcommand("bench", "full SIL loop against bare mj_step on the same model");
  bench->add_option("--scenario", options->scenario_path, "scenario (default: a long line)");
  bench->add_option("--steps", options->steps, "physics steps to time (default 20000)");
  bench->add_flag("--json", options->json, "print one JSON object");
  bench->callback([options]() { SetExitCode(RunBench(*options)); });
}

}  // namespace tacsim::app
