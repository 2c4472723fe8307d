// tacsim bench [--json] [--scenario FILE] [--steps N] [--set key=value ...]: the full SIL loop
// against a bare mj_step loop on the same compiled model, in the same process, both in contact
// with the wall; and the same full loop with logging off, to give what logging costs.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/commands.h"
#include "scenario/scenario_io.h"
#include "sim/bare_step_timer.h"
#include "sim/simulation.h"

namespace tacsim::app {
namespace {

struct BenchOptions {
  std::string scenario_path;
  std::vector<std::string> overrides;
  int64_t steps = 20000;
  bool json = false;
};

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// the logged and the unlogged loop take turns in chunks this long, so a disturbance from other
// processes (this VM is shared) falls on both alike instead of on one of them
constexpr int64_t kChunkSteps = 100;

// flies until the path runs, so every loop is measured in contact; false if it never does
bool FlyToFollow(sim::Simulation* simulation) {
  while (simulation->Step() &&
         simulation->mission_output().state != control::MissionState::kFollow) {
  }
  return simulation->mission_output().state == control::MissionState::kFollow;
}

// CPU time of this thread: unlike the wall clock it does not count the time other processes
// hold the core, which on a shared VM is most of the noise
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct LoopTime {
  int64_t steps = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

// up to `steps` more ticks, timed into *time; returns the ticks run
int64_t TimeSteps(sim::Simulation* simulation, int64_t steps, LoopTime* time) {
  int64_t done = 0;
  const double cpu_start_s = ThreadCpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  for (; done < steps && simulation->Step(); ++done) {
  }
  time->wall_s += Seconds(start);
  time->cpu_s += ThreadCpuSeconds() - cpu_start_s;
  time->steps += done;
  return done;
}

int RunBench(const BenchOptions& options) {
  Scenario scenario;
  try {
    scenario = options.scenario_path.empty()
                   ? LoadScenarioString(
                         "name: bench\nduration_s: 600\n"
                         "mission: {trajectory: {type: line, length_m: 4.0, speed_mps: 0.1}}\n"
                         "wall: {width_m: 12}\n",
                         "bench", options.overrides)
                   : LoadScenarioFile(options.scenario_path, options.overrides);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  sim::Simulation simulation(scenario);
  // the same run with logging off (logging does not feed back); freed after its timing, so the
  // peak RSS stays that of one run plus the bare loop's replay
  auto unlogged = std::make_unique<sim::Simulation>(scenario);
  if (!FlyToFollow(&simulation) || !FlyToFollow(unlogged.get())) {
    std::cerr << "tacsim bench: the mission never reached FOLLOW\n";
    return 1;
  }
  unlogged->set_logging(false);
  // the bare loop's commands, recorded untimed from a third copy of the same run (the runs are
  // deterministic: it flies the very stretch the timed loop flies), so its bookkeeping is never
  // billed to either loop
  sim::BareStepTimer bare(simulation.plant().world(), options.steps);
  // the same replay on the reference variant: only the balls and the legs can collide
  sim::BareStepTimer reference(simulation.plant().world(), options.steps,
                               sim::BareStepTimer::Collisions::kReference);
  {
    sim::Simulation recording(scenario);
    FlyToFollow(&recording);
    for (int64_t i = 0; i < options.steps && recording.Step(); ++i) {
      bare.Record(recording.plant().world());
      reference.Record(recording.plant().world());
    }
  }
  // the full loop, the unlogged loop and the bare loop in turns, each going first in one turn of
  // three, so a disturbance from other processes falls on all of them alike
  LoopTime full, no_log, bare_time, reference_time;
  const auto time_replay = [](sim::BareStepTimer* timer, int64_t steps, LoopTime* time) {
    const double cpu_start_s = ThreadCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    const int64_t done = timer->ReplayNext(steps);
    time->wall_s += Seconds(start);
    time->cpu_s += ThreadCpuSeconds() - cpu_start_s;
    time->steps += done;
    return done;
  };
  // the reference replay follows every bare one, so both see the same disturbances
  const auto time_bare = [&](int64_t steps) {
    const int64_t done = time_replay(&bare, steps, &bare_time);
    time_replay(&reference, done, &reference_time);
    return done;
  };
  for (int64_t turn = 0; full.steps < options.steps; ++turn) {
    const int64_t chunk = std::min(kChunkSteps, options.steps - full.steps);
    int64_t done = 0;
    if (turn % 3 == 0) {
      done = TimeSteps(&simulation, chunk, &full);
      TimeSteps(unlogged.get(), done, &no_log);
      time_bare(done);
    } else if (turn % 3 == 1) {
      done = TimeSteps(&simulation, TimeSteps(unlogged.get(), chunk, &no_log), &full);
      time_bare(done);
    } else {
      done = TimeSteps(&simulation, TimeSteps(unlogged.get(), time_bare(chunk), &no_log), &full);
    }
    if (done < chunk) break;  // the run (or the recording) ended
  }
  const int64_t full_steps = full.steps;
  unlogged.reset();
  const bool in_contact = simulation.plant().truth().ball[0].in_contact;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double steps_per_s = full_steps / full.wall_s;
  const double bare_steps_per_s = bare_time.steps / bare_time.wall_s;
  // full/bare speed from CPU time per step: the wall clock also counts the time other processes
  // hold the core
  const double ratio = (bare_time.cpu_s / bare_time.steps) / (full.cpu_s / full.steps);
  const double ratio_wall = steps_per_s / bare_steps_per_s;
  const double unlogged_steps_per_s = no_log.steps / no_log.wall_s;
  const double reference_bare_steps_per_s = reference_time.steps / reference_time.wall_s;
  // the flight model's step time over the reference's (CPU time): 1 = no collision work wasted
  const double model_cost_vs_reference =
      (bare_time.cpu_s / bare_time.steps) / (reference_time.cpu_s / reference_time.steps);
  // extra CPU time per step of the logged loop over the unlogged one
  const double logging_cost_pct =
      100.0 * ((full.cpu_s / full.steps) / (no_log.cpu_s / no_log.steps) - 1.0);
  const double dt_s = 1.0 / scenario.physics.rate_hz;
  nlohmann::ordered_json j;
  j["steps"] = full_steps;
  j["physics_rate_hz"] = scenario.physics.rate_hz;
  j["steps_per_s"] = steps_per_s;
  j["bare_steps_per_s"] = bare_steps_per_s;
  j["ratio"] = ratio;
  j["ratio_wall"] = ratio_wall;
  j["reference_bare_steps_per_s"] = reference_bare_steps_per_s;
  j["model_cost_vs_reference"] = model_cost_vs_reference;
  j["steps_per_s_no_log"] = unlogged_steps_per_s;
  j["logging_cost_pct"] = logging_cost_pct;
  j["realtime_factor"] = steps_per_s * dt_s;
  j["bare_realtime_factor"] = bare_steps_per_s * dt_s;
  j["peak_rss_mb"] = usage.ru_maxrss / 1024.0;
  j["in_contact_at_end"] = in_contact;
  if (options.json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "full SIL loop: " << steps_per_s << " steps/s (" << steps_per_s * dt_s
              << "x real time)\nbare mj_step: " << bare_steps_per_s << " steps/s\nratio " << ratio
              << " (CPU time per step; wall clock " << ratio_wall
              << ")\nreference model (only balls and legs collide): " << reference_bare_steps_per_s
              << " steps/s; the flight model's step costs " << model_cost_vs_reference
              << "x the reference's\npeak RSS " << usage.ru_maxrss / 1024.0
              << " MB\nlogging off: " << unlogged_steps_per_s << " steps/s (logging costs "
              << logging_cost_pct << " %)\n";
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
  bench->add_option("--set", options->overrides,
                    "override key.path=value (YAML value), e.g. physics.rate_hz=2000");
  bench->add_flag("--json", options->json, "print one JSON object");
  bench->callback([options]() { SetExitCode(RunBench(*options)); });
}

}  // namespace tacsim::app
