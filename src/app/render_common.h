#pragma once
// What `tacsim render`, `tacsim view` and `tacsim run --video` share: the scenario arguments
// (SCENARIO.yaml, --seed, --set, --duration) and building the Simulation from them, the frame
// arguments (--camera, --quality, --width, --height, --fps) and the exit status of a rendering
// failure. No GL here, so it compiles with TACSIM_BUILD_RENDER off.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/render_error.h"
#include "render/render_options.h"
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

/// --camera, --quality, --width, --height, --fps, --floor-grid as given (defaults: the initial
/// values).
struct FrameArgs {
  std::string camera = "side";
  std::string quality = "fast";
  int width = 640;
  int height = 480;
  double fps = 30.0;
  double floor_grid_m = 2.0;  ///< render::FrameOptions::floor_grid_m
  int geom_slices = 16;       ///< render::FrameOptions::geom_slices (stacks: half of it)
};

/// Adds the frame arguments to `command`; `cameras` are the accepted --camera values, `surface`
/// names what is sized ("frame", "window"), `fps_help` says what --fps means there.
void AddFrameArgs(CLI::App* command, FrameArgs* args, const std::vector<std::string>& cameras,
                  const std::string& surface, const std::string& fps_help);

#if TACSIM_HAVE_RENDER
/// The frame the arguments ask for (text panel and paths on); the values were checked by CLI11.
render::FrameOptions ToFrameOptions(const FrameArgs& args);
#endif

/// The exit status of a rendering failure: 2 bad options, 3 unavailable, 1 output failed.
int RenderExitCode(const render::RenderError& error);

/// Prints `command: message` (`command: rendering skipped: message` when unavailable) and
/// returns RenderExitCode(error).
int FailRender(const char* command, const render::RenderError& error);

/// Prints that this tacsim was built without rendering; returns kExitRenderUnavailable.
int RenderingNotBuilt(const char* command);

}  // namespace tacsim::app
