// tacsim render SCENARIO.yaml --out run.mp4 [--camera side|top|follow] [--width --height --fps]
//   [--backend osmesa|egl] [--png-dir DIR] [--quality fast|high] [--seed N] [--set k=v ...]
//   [--duration S] [--benchmark]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/render_common.h"

#if TACSIM_HAVE_RENDER
#include "render/video_recorder.h"
#endif

namespace tacsim::app {
namespace {

struct RenderCommandOptions {
  ScenarioArgs scenario;
  FrameArgs frame;  // 640x480 at 30 fps, side camera, fast
  std::string out;
  std::string png_dir;
  std::string backend = "osmesa";
  bool no_text = false;
  bool no_paths = false;
  bool benchmark = false;
};

#if TACSIM_HAVE_RENDER

void PrintBenchmark(const render::VideoOptions& options, const render::VideoRecorder& recorder,
                    double sim_wall_s, double total_wall_s) {
  const render::RenderStats& stats = recorder.stats();
  const double frames = static_cast<double>(std::max<int64_t>(stats.frames, 1));
  const double render_s = stats.scene_s + stats.read_s;
  std::printf(
      "render benchmark: %dx%d %s %s %s, %lld frames\n"
      "  per frame: scene %.2f ms, readPixels %.2f ms, encode/write %.2f ms\n"
      "  rendering %.1f fps (scene + readPixels), %.1f fps with encoding\n"
      "  setup %.2f s, simulation %.2f s, total %.2f s wall\n",
      options.frame.width, options.frame.height, recorder.context_description().c_str(),
      render::ToString(options.frame.quality), render::ToString(options.frame.camera),
      static_cast<long long>(stats.frames), 1e3 * stats.scene_s / frames,
      1e3 * stats.read_s / frames, 1e3 * stats.encode_s / frames,
      render_s > 0 ? frames / render_s : 0.0,
      render_s + stats.encode_s > 0 ? frames / (render_s + stats.encode_s) : 0.0, stats.setup_s,
      sim_wall_s, total_wall_s);
  if (!options.compare_frame) return;
  const double compare_s = stats.compare_scene_s + stats.compare_read_s;
  std::printf(
      "  previous defaults (floor grid %.2g m, the model's geom tessellation), the same frames in "
      "turns: scene %.2f ms, "
      "readPixels %.2f ms, %.1f fps; the chosen options render %.2fx as fast\n",
      options.compare_frame->floor_grid_m, 1e3 * stats.compare_scene_s / frames,
      1e3 * stats.compare_read_s / frames, compare_s > 0 ? frames / compare_s : 0.0,
      render_s > 0 ? compare_s / render_s : 0.0);
}

int RenderScenario(const RenderCommandOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<sim::Simulation> simulation = LoadSimulation(options.scenario, "tacsim render");
  if (!simulation) return 2;

  render::VideoOptions video;
  video.frame = ToFrameOptions(options.frame);
  video.frame.text_panel = !options.no_text;
  video.frame.paths = !options.no_paths;
  video.backend = *render::ParseBackend(options.backend);
  video.mp4_path = options.out;
  video.png_dir = options.png_dir;
  video.allow_no_output = options.benchmark;
  // the benchmark also times the previous defaults, frame by frame, in the same run
  if (options.benchmark) video.compare_frame = render::PreviousDefaults(video.frame);

  render::RenderError error;
  std::unique_ptr<render::VideoRecorder> recorder =
      render::VideoRecorder::Create(*simulation, video, &error);
  if (!recorder) return FailRender("tacsim render", error);
  double sim_wall_s = 0.0;
  while (true) {
    const auto step_start = std::chrono::steady_clock::now();
    const bool running = simulation->Step();
    sim_wall_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
    if (!running) break;
    recorder->OnTick(*simulation);
  }
  const sim::RunResult result = simulation->Finish();
  const bool written = recorder->Close(&error);
  const double total_wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::string outputs = options.out;
  if (!options.png_dir.empty()) outputs += (outputs.empty() ? "" : " and ") + options.png_dir;
  std::cout << "tacsim render: " << simulation->scenario().name << " seed "
            << simulation->scenario().seed << ": " << recorder->frames_written() << " frames ("
            << options.frame.width << "x" << options.frame.height << ", " << options.frame.fps
            << " fps, " << options.frame.camera << " camera, " << recorder->context_description()
            << ") of " << result.sim_time_s << " s simulated in " << total_wall_s << " s"
            << (outputs.empty() ? "" : " -> " + outputs) << "\n";
  if (options.benchmark) PrintBenchmark(video, *recorder, sim_wall_s, total_wall_s);
  if (!written) return FailRender("tacsim render", error);
  if (!result.ok) {
    std::cerr << "tacsim render: the run FAILED at " << result.failure_time_s
              << " s: " << result.failure << "\n";
    return 1;
  }
  return 0;
}

#endif  // TACSIM_HAVE_RENDER

}  // namespace

void RegisterRenderCommand(CLI::App* app) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* command =
      app->add_subcommand("render", "render a run off-screen into an MP4 or PNG frames");
  AddScenarioArgs(command, &options->scenario);
  command->add_option("--out", options->out, "H.264 MP4 to write (ffmpeg, libx264, yuv420p)");
  command->add_option("--png-dir", options->png_dir, "also/instead write frame_NNNNNN.png here");
  AddFrameArgs(command, &options->frame, {"side", "top", "follow"}, "frame",
               "frames per second of simulated time");
  command->add_option("--backend", options->backend, "off-screen GL: osmesa or egl")
      ->check(CLI::IsMember(NamesOf(render::kBackends)))
      ->capture_default_str();
  command->add_flag("--no-text", options->no_text, "no text panel");
  command->add_flag("--no-paths", options->no_paths, "no TCP paths and force arrow");
  command->add_flag("--benchmark", options->benchmark,
                    "print render timings; --out/--png-dir become optional");
  command->callback([options]() {
#if TACSIM_HAVE_RENDER
    if (options->out.empty() && options->png_dir.empty() && !options->benchmark) {
      std::cerr << "tacsim render: give --out FILE.mp4 and/or --png-dir DIR\n";
      SetExitCode(2);
      return;
    }
    SetExitCode(RenderScenario(*options));
#else
    SetExitCode(RenderingNotBuilt("tacsim render"));
#endif
  });
}

}  // namespace tacsim::app
