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

Scenario LoadBenchScenario(const BenchOptions& options) {
  return options.scenario_path.empty()
             ? LoadScenarioString(
                   "name: bench\nduration_s: 600\n"
                   "mission: {trajectory: {type: line, length_m: 4.0, speed_mps: 0.1}}\n"
                   "wall: {width_m: 12}\n",
                   "bench", options.overrides)
             : LoadScenarioFile(options.scenario_path, options.overrides);
}

// the bare loops' commands, recorded untimed from another copy of the same run (the runs are
// deterministic: it flies the very stretch the timed loop flies), so its bookkeeping is never
// billed to either loop
void RecordBareCommands(const Scenario& scenario, int64_t steps, sim::BareStepTimer* bare,
                        sim::BareStepTimer* reference) {
  sim::Simulation recording(scenario);
  FlyToFollow(&recording);
  for (int64_t i = 0; i < steps && recording.Step(); ++i) {
    bare->Record(recording.plant().world());
    reference->Record(recording.plant().world());
  }
}

// up to `steps` more replayed bare steps, timed into *time; returns the steps replayed
int64_t TimeReplay(sim::BareStepTimer* timer, int64_t steps, LoopTime* time) {
  const double cpu_start_s = ThreadCpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  const int64_t done = timer->ReplayNext(steps);
  time->wall_s += Seconds(start);
  time->cpu_s += ThreadCpuSeconds() - cpu_start_s;
  time->steps += done;
  return done;
}

struct BenchLoops {
  sim::Simulation* full;      ///< the full SIL loop
  sim::Simulation* unlogged;  ///< the same with logging off
  sim::BareStepTimer* bare;
  sim::BareStepTimer* reference;  ///< the bare loop on the reference variant
};

struct BenchTimes {
  LoopTime full, no_log, bare, reference;
};

// the full loop, the unlogged loop and the bare loop in turns, each going first in one turn of
// three, so a disturbance from other processes falls on all of them alike
BenchTimes TimeLoopsInTurns(const BenchLoops& loops, int64_t steps) {
  BenchTimes t;
  // the reference replay follows every bare one, so both see the same disturbances
  const auto time_bare = [&](int64_t chunk) {
    const int64_t done = TimeReplay(loops.bare, chunk, &t.bare);
    TimeReplay(loops.reference, done, &t.reference);
    return done;
  };
  for (int64_t turn = 0; t.full.steps < steps; ++turn) {
    const int64_t chunk = std::min(kChunkSteps, steps - t.full.steps);
    int64_t done = 0;
    if (turn % 3 == 0) {
      done = TimeSteps(loops.full, chunk, &t.full);
      TimeSteps(loops.unlogged, done, &t.no_log);
      time_bare(done);
    } else if (turn % 3 == 1) {
      done = TimeSteps(loops.full, TimeSteps(loops.unlogged, chunk, &t.no_log), &t.full);
      time_bare(done);
    } else {
      done = TimeSteps(loops.full, TimeSteps(loops.unlogged, time_bare(chunk), &t.no_log), &t.full);
    }
    if (done < chunk) break;  // the run (or the recording) ended
  }
  return t;
}

// the figures bench prints, from the loops' times
nlohmann::ordered_json BenchJson(const BenchTimes& t, int physics_rate_hz, double peak_rss_mb,
                                 bool in_contact) {
  const LoopTime& full = t.full;
  const LoopTime& bare = t.bare;
  const double steps_per_s = full.steps / full.wall_s;
  const double bare_steps_per_s = bare.steps / bare.wall_s;
  const double dt_s = 1.0 / physics_rate_hz;
  nlohmann::ordered_json j;
  j["steps"] = full.steps;
  j["physics_rate_hz"] = physics_rate_hz;
  j["steps_per_s"] = steps_per_s;
  j["bare_steps_per_s"] = bare_steps_per_s;
  // full/bare speed from CPU time per step: the wall clock also counts the time other processes
  // hold the core
  j["ratio"] = (bare.cpu_s / bare.steps) / (full.cpu_s / full.steps);
  j["ratio_wall"] = steps_per_s / bare_steps_per_s;
  j["reference_bare_steps_per_s"] = t.reference.steps / t.reference.wall_s;
  // the flight model's step time over the reference's (CPU time): 1 = no collision work wasted
  j["model_cost_vs_reference"] =
      (bare.cpu_s / bare.steps) / (t.reference.cpu_s / t.reference.steps);
  j["steps_per_s_no_log"] = t.no_log.steps / t.no_log.wall_s;
  // extra CPU time per step of the logged loop over the unlogged one
  j["logging_cost_pct"] =
      100.0 * ((full.cpu_s / full.steps) / (t.no_log.cpu_s / t.no_log.steps) - 1.0);
  j["realtime_factor"] = steps_per_s * dt_s;
  j["bare_realtime_factor"] = bare_steps_per_s * dt_s;
  j["peak_rss_mb"] = peak_rss_mb;
  j["in_contact_at_end"] = in_contact;
  return j;
}

void PrintBenchText(const nlohmann::ordered_json& j) {
  const auto num = [&](const char* key) { return j[key].get<double>(); };
  std::cout << "full SIL loop: " << num("steps_per_s") << " steps/s (" << num("realtime_factor")
            << "x real time)\nbare mj_step: " << num("bare_steps_per_s") << " steps/s\nratio "
            << num("ratio") << " (CPU time per step; wall clock " << num("ratio_wall")
            << ")\nreference model (only balls and legs collide): "
            << num("reference_bare_steps_per_s") << " steps/s; the flight model's step costs "
            << num("model_cost_vs_reference") << "x the reference's\npeak RSS "
            << num("peak_rss_mb") << " MB\nlogging off: " << num("steps_per_s_no_log")
            << " steps/s (logging costs " << num("logging_cost_pct") << " %)\n";
}

int RunBench(const BenchOptions& options) {
  Scenario scenario;
  try {
    scenario = LoadBenchScenario(options);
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
  sim::BareStepTimer bare(simulation.plant().world(), options.steps);
  // the same replay on the reference variant: only the balls and the legs can collide
  sim::BareStepTimer reference(simulation.plant().world(), options.steps,
                               sim::BareStepTimer::Collisions::kReference);
  RecordBareCommands(scenario, options.steps, &bare, &reference);
  const BenchTimes times =
      TimeLoopsInTurns({&simulation, unlogged.get(), &bare, &reference}, options.steps);
  unlogged.reset();
  const bool in_contact = simulation.plant().truth().ball[0].in_contact;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const nlohmann::ordered_json j =
      BenchJson(times, scenario.physics.rate_hz, usage.ru_maxrss / 1024.0, in_contact);
  if (options.json) {
    std::cout << j.dump() << "\n";
  } else {
    PrintBenchText(j);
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
