// tacsim view SCENARIO.yaml [--camera side|top|follow|free] [--width --height] [--speed X]
//   [--paused] [--quality fast|high] [--seed N] [--set k=v ...] [--duration S]
//   [--screenshot FILE --frames N]
#include <iostream>

#include "app/commands.h"
#include "app/render_common.h"

#if TACSIM_HAVE_RENDER
#include "render/viewer.h"
#endif

namespace tacsim::app {
namespace {

struct ViewCommandOptions {
  ScenarioArgs scenario;
  FrameArgs frame{"side", "fast", 1024, 768, 30.0};
  double speed = 1.0;
  bool paused = false;
  std::string screenshot;
  int frames = 30;
};

#if TACSIM_HAVE_RENDER

int ViewScenario(const ViewCommandOptions& options) {
  std::unique_ptr<sim::Simulation> simulation = LoadSimulation(options.scenario, "tacsim view");
  if (!simulation) return 2;
  render::ViewerOptions viewer;
  viewer.frame = ToFrameOptions(options.frame);
  viewer.speed = options.speed;
  viewer.start_paused = options.paused;
  viewer.screenshot_path = options.screenshot;
  viewer.frames = options.frames;
  const render::RenderError error = render::RunViewer(simulation.get(), viewer);
  if (!error.ok()) return FailRender("tacsim view", error);
  if (!options.screenshot.empty()) {
    std::cout << "tacsim view: " << options.frames << " frames, screenshot " << options.screenshot
              << "\n";
  } else {
    std::cout << "tacsim view: closed at "
              << simulation->plant().clock().ToSeconds(simulation->tick()) << " s simulated\n";
  }
  return 0;
}

#endif  // TACSIM_HAVE_RENDER

}  // namespace

void RegisterViewCommand(CLI::App* app) {
  auto options = std::make_shared<ViewCommandOptions>();
  CLI::App* command = app->add_subcommand(
      "view", "watch a run live in a window (space pause, right step, +/- speed, c camera)");
  AddScenarioArgs(command, &options->scenario);
  AddFrameArgs(command, &options->frame, NamesOf(render::kCameraModes), "window",
               "single step / screenshot frame rate [1/s]");
  command->add_option("--speed", options->speed, "simulated seconds per real second (0.125-8)")
      ->check(CLI::Range(0.125, 8.0))
      ->capture_default_str();
  command->add_flag("--paused", options->paused, "start paused");
  command->add_option("--screenshot", options->screenshot,
                      "render --frames frames without waiting, save the last as PNG, exit");
  command->add_option("--frames", options->frames, "frames before the screenshot")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->callback([options]() {
#if TACSIM_HAVE_RENDER
    SetExitCode(ViewScenario(*options));
#else
    SetExitCode(RenderingNotBuilt("tacsim view"));
#endif
  });
}

}  // namespace tacsim::app
