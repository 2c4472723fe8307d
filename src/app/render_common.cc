#include "app/render_common.h"

#include <iostream>

#include "scenario/scenario_io.h"

namespace tacsim::app {

void AddScenarioArgs(CLI::App* command, ScenarioArgs* args) {
  command->add_option("scenario", args->path, "scenario YAML file")->required();
  args->seed_option =
      command->add_option("--seed", args->seed, "random seed (overrides the scenario's)");
  command->add_option("--set", args->overrides, "override key.path=value (YAML value)");
  command->add_option("--duration", args->duration_s,
                      "simulated seconds (overrides duration_s; the mission may end earlier)");
}

std::unique_ptr<sim::Simulation> LoadSimulation(const ScenarioArgs& args, const char* command) {
  Scenario scenario;
  try {
    scenario = LoadScenarioFile(args.path, args.overrides);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return nullptr;
  }
  if (args.seed_option != nullptr && args.seed_option->count() > 0) scenario.seed = args.seed;
  if (args.duration_s < 0.0) {
    std::cerr << command << ": --duration must be positive\n";
    return nullptr;
  }
  if (args.duration_s > 0.0) scenario.duration_s = args.duration_s;
  try {
    return std::make_unique<sim::Simulation>(scenario);
  } catch (const std::exception& e) {
    std::cerr << args.path << ": " << e.what() << "\n";
    return nullptr;
  }
}

}  // namespace tacsim::app
