#pragma once
// What `tacsim render`, `tacsim view` and `tacsim run --video` share: the scenario arguments
// (SCENARIO.yaml, --seed, --set, --duration) and building the Simulation from them. No GL here,
// so it compiles with TACSIM_BUILD_RENDER off.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/simulation.h"

namespace tacsim::app {

/// Exit status when rendering cannot happen on this machine (no GL context, no display, no
/// ffmpeg, or a build without rendering).
constexpr int kExitRenderUnavailable = 3;

struct ScenarioArgs {
  std::string path;
  std::vector<std::string> overrides;
  int64_t seed = 0;
  double duration_s = 0.0;  ///< > 0: replaces the scenario's duration_s
  CLI::Option* seed_option = nullptr;
};

/// Adds the positional SCENARIO and --seed, --set, --duration to `command`.
void AddScenarioArgs(CLI::App* command, ScenarioArgs* args);

/// The Simulation of the scenario; nullptr after printing `command: problem` (exit status 2).
std::unique_ptr<sim::Simulation> LoadSimulation(const ScenarioArgs& args, const char* command);

}  // namespace tacsim::app
