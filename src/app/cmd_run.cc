// tacsim run SCENARIO.yaml [--out DIR] [--seed N] [--set key.path=value ...] [--force]
//            [--video FILE] [--flight-record] [--mcap]
#include <chrono>
#include <iostream>

#include "app/commands.h"
#include "app/run_mcap_export.h"
#include "app/run_video.h"
#include "app/test_switches.h"
#include "campaign/exit_status.h"
#include "campaign/run_folder.h"
#include "core/test_defect.h"
#include "scenario/envelope.h"
#include "scenario/scenario_io.h"
#include "sim/simulation.h"

namespace tacsim::app {
namespace {

struct RunOptions {
  std::string scenario_path;
  std::string out_dir;
  int64_t seed = 0;
  bool seed_given = false;
  std::vector<std::string> overrides;
  bool force = false;
  std::string video;           ///< also record an MP4 while running
  bool flight_record = false;  ///< also write flight_record.txt (onboard/flight_record.h)
  bool mcap = false;           ///< also write run.mcap for Foxglove, from the finished folder
};

int RunScenario(const RunOptions& options) {
  Scenario scenario;
  try {
    scenario = LoadScenarioFile(options.scenario_path, options.overrides);
  } catch (const std::exception& e) {
    return FailWith("tacsim run", e);
  }
  WarnIfTestDefectActive("tacsim run");
  if (options.seed_given && !core::TestDefectActive(core::TestDefect::kSeedIgnored)) {
    scenario.seed = options.seed;
  }
  for (const std::string& warning : EnvelopeWarnings(scenario)) {
    std::cerr << "tacsim run: warning: " << options.scenario_path << ": " << warning << "\n";
  }
  if (const std::string warning = DurationWarning(scenario); !warning.empty()) {
    std::cerr << "tacsim run: warning: " << options.scenario_path << ": " << warning << "\n";
  }
  const std::string out_dir =
      options.out_dir.empty() ? "runs/" + scenario.name + "-seed" + std::to_string(scenario.seed)
                              : options.out_dir;
  try {
    PrepareRunFolder(out_dir, options.force);
  } catch (const std::exception& e) {
    return FailWith("tacsim run", e);
  }

  std::unique_ptr<sim::Simulation> simulation;
  try {
    simulation = std::make_unique<sim::Simulation>(scenario);
  } catch (const std::exception& e) {
    std::cerr << options.scenario_path << ": " << e.what() << "\n";
    return 2;
  }
  simulation->set_flight_record(options.flight_record);
  std::unique_ptr<RunVideo> video;
  if (!options.video.empty()) {
    std::string message;
    int code = 0;
    video = StartRunVideo(*simulation, options.video, &message, &code);
    if (!video) {
      std::cerr << "tacsim run: " << message << "\n";
      return code;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  while (simulation->Step()) {
    if (video) video->OnTick(*simulation);
  }
  const sim::RunResult result = simulation->Finish();
  std::string video_error;
  if (video && !video->Finish(&video_error)) {
    std::cerr << "tacsim run: video: " << video_error << "\n";
  }
  const double wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  try {
    const metrics::RunMetrics metrics = ScoreRun(result, scenario);
    WriteRunFolder(out_dir, scenario, simulation->plant().xml(), result, metrics, wall_time_s);
    if (options.flight_record) {
      WriteFileAtomic(out_dir + "/flight_record.txt", simulation->flight_record());
    }
    // from the run folder's files, after they are complete: the simulation never sees it
    if (options.mcap) ExportRunMcap(out_dir, out_dir + "/run.mcap");
    std::cout << "tacsim run: " << scenario.name << " seed " << scenario.seed << ": "
              << (result.ok ? "ok" : "FAILED (" + result.failure + ")") << ", mission "
              << result.mission_outcome << ", " << result.sim_time_s << " s simulated in "
              << wall_time_s << " s; coverage " << metrics.coverage_pct << " %, yaw error mean "
              << metrics.yaw_error_deg.mean << " deg\n  results: " << out_dir << "\n";
  } catch (const std::exception& e) {
    std::cerr << "tacsim run: cannot write results: " << e.what() << "\n";
    return 1;
  }
  if (!result.ok) return 1;
  return result.mission_outcome == "completed" ? 0 : kExitMissionIncomplete;
}

}  // namespace

void RegisterRunCommand(CLI::App* app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app->add_subcommand("run", "run one scenario headless into a run folder");
  run->add_option("scenario", options->scenario_path, "scenario YAML file")->required();
  run->add_option("--out", options->out_dir, "run folder (default runs/NAME-seedN)");
  run->add_option("--seed", options->seed, "random seed (overrides the scenario's)");
  run->add_option("--set", options->overrides, "override key.path=value (YAML value)");
  run->add_flag("--force", options->force, "replace an existing run folder");
  run->add_option("--video", options->video,
                  "also record an MP4 while running (side camera, 640x480, 30 fps)");
  run->add_flag("--flight-record", options->flight_record,
                "also write flight_record.txt: the flight stack's samples and answers, tick by "
                "tick, for driving the installed stack without the simulator");
  run->add_flag("--mcap", options->mcap,
                "also write run.mcap for Foxglove (docs/foxglove.md) from the run folder");
  run->callback([options, run]() {
    options->seed_given = run->count("--seed") > 0;
    SetExitCode(RunScenario(*options));
  });
}

}  // namespace tacsim::app
