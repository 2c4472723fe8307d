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

void AddFrameArgs(CLI::App* command, FrameArgs* args, const std::vector<std::string>& cameras,
                  const std::string& surface, const std::string& fps_help) {
  std::string camera_help;
  for (size_t i = 0; i < cameras.size(); ++i) {
    camera_help += (i == 0 ? "" : i + 1 == cameras.size() ? " or " : ", ") + cameras[i];
  }
  command->add_option("--camera", args->camera, camera_help)
      ->check(CLI::IsMember(cameras))
      ->capture_default_str();
  command->add_option("--width", args->width, surface + " width [px]")->capture_default_str();
  command->add_option("--height", args->height, surface + " height [px]")->capture_default_str();
  command->add_option("--fps", args->fps, fps_help)->capture_default_str();
  command->add_option("--quality", args->quality, "fast (no shadows, no MSAA) or high")
      ->check(CLI::IsMember(NamesOf(render::kQualities)))
      ->capture_default_str();
  command
      ->add_option("--floor-grid", args->floor_grid_m,
                   "grid spacing the floor is drawn with [m] (0.1 = the model's own, slower)")
      ->check(CLI::Range(0.01, 100.0))
      ->capture_default_str();
  command
      ->add_option("--geom-slices", args->geom_slices,
                   "slices the round geoms are drawn with, stacks half of it (0 = the model's "
                   "own 28 and 16, slower)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
}

#if TACSIM_HAVE_RENDER
render::FrameOptions ToFrameOptions(const FrameArgs& args) {
  render::FrameOptions frame;
  frame.width = args.width;
  frame.height = args.height;
  frame.fps = args.fps;
  frame.camera = *render::ParseCameraMode(args.camera);
  frame.quality = *render::ParseQuality(args.quality);
  frame.floor_grid_m = args.floor_grid_m;
  frame.geom_slices = args.geom_slices;
  frame.geom_stacks = args.geom_slices / 2;
  return frame;
}
#endif

int RenderExitCode(const render::RenderError& error) {
  switch (error.kind) {
    case render::RenderFailure::kNone:
      return 0;
    case render::RenderFailure::kBadOptions:
      return 2;
    case render::RenderFailure::kUnavailable:
      return kExitRenderUnavailable;
    case render::RenderFailure::kOutput:
      return 1;
  }
  return 1;
}

int FailRender(const char* command, const render::RenderError& error) {
  const bool skipped = error.kind == render::RenderFailure::kUnavailable;
  std::cerr << command << ": " << (skipped ? "rendering skipped: " : "") << error.message << "\n";
  return RenderExitCode(error);
}

int RenderingNotBuilt(const char* command) {
  std::cerr
      << command
      << ": rendering skipped: tacsim was built without rendering (TACSIM_BUILD_RENDER=OFF)\n";
  return kExitRenderUnavailable;
}

}  // namespace tacsim::app
