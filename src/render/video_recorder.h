#pragma once
// Records a running Simulation off-screen: one frame every 1/fps of simulated time, to an H.264
// MP4 (ffmpeg pipe) and/or numbered PNG files. Works as a per-tick hook, so `tacsim render` and
// `tacsim run --video` share it:
//
//   auto recorder = render::VideoRecorder::Create(simulation, options, &error);
//   while (simulation.Step()) recorder->OnTick(simulation);
//   recorder->Close(&error);

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera_rig.h"
#include "render/gl_context.h"
#include "render/render_error.h"
#include "render/render_options.h"
#include "render/run_overlay.h"
#include "sim/simulation.h"

namespace tacsim::render {

class FfmpegPipe;
class SceneRenderer;

struct VideoOptions {
  FrameOptions frame;
  Backend backend = Backend::kOsmesa;
  std::string mp4_path;  ///< empty: no MP4
  std::string png_dir;   ///< empty: no PNG frames (frame_000000.png, ...)
  /// Neither MP4 nor PNG: frames are rendered and read back, then dropped (benchmarks).
  bool allow_no_output = false;
  /// Benchmarks: every frame is also rendered and read back with these options first (never
  /// written), timed into RenderStats::compare_*.
  std::optional<FrameOptions> compare_frame;
  /// The fixed camera of frame.camera == kFree (default: the top framing); kept in front of the
  /// wall like every other camera.
  std::optional<CameraPose> free_camera;
};

/// Where the time of a recording went (wall clock, for --benchmark; never used in the run).
struct RenderStats {
  int64_t frames = 0;
  double scene_s = 0.0;          ///< mjv_updateScene + overlays + mjr_render + text
  double read_s = 0.0;           ///< mjr_readPixels (includes the llvmpipe flush)
  double encode_s = 0.0;         ///< pipe to ffmpeg and PNG files
  double setup_s = 0.0;          ///< context, mjr_makeContext, ffmpeg start
  double compare_scene_s = 0.0;  ///< the same for VideoOptions::compare_frame
  double compare_read_s = 0.0;
};

/// Simulated time [us] of frame `index` at `fps`: the first tick at or after index / fps.
int64_t FrameTimeMicros(int64_t index, double fps);

class VideoRecorder {
 public:
  /// Checks the options, makes the GL context and the outputs. nullptr and `*error` when it
  /// cannot: kBadOptions, kUnavailable (no context, no ffmpeg) or kOutput (PNG folder).
  static std::unique_ptr<VideoRecorder> Create(const sim::Simulation& simulation,
                                               const VideoOptions& options, RenderError* error);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// Call after every Simulation::Step that returned true: updates the overlays and writes the
  /// frames that are due. After an output failure it does nothing (Close reports it).
  void OnTick(const sim::Simulation& simulation);

  /// Finishes the MP4; false and `*error` when any output failed.
  bool Close(RenderError* error);

  const RenderStats& stats() const { return stats_; }
  int64_t frames_written() const { return next_frame_; }
  std::string context_description() const;

 private:
  VideoRecorder() = default;
  void RenderFrame(const sim::Simulation& simulation);
  void WriteFrame();

  VideoOptions options_;
  // declared before the renderer: the renderer's GL objects go first
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<SceneRenderer> compare_renderer_;
  std::vector<unsigned char> compare_pixels_;
  std::unique_ptr<FfmpegPipe> ffmpeg_;
  std::unique_ptr<CameraRig> rig_;
  RunOverlay overlay_;
  std::vector<unsigned char> pixels_;
  int64_t next_frame_ = 0;
  RenderStats stats_;
  RenderError failure_;
  bool closed_ = false;
};

}  // namespace tacsim::render
