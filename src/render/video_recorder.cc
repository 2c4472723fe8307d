#include "render/video_recorder.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "render/ffmpeg_pipe.h"
#include "render/png_io.h"
#include "render/scene_renderer.h"

namespace tacsim::render {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string PngFramePath(const std::string& dir, int64_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06lld.png", static_cast<long long>(index));
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

int64_t FrameTimeMicros(int64_t index, double fps) {
  // the small tolerance keeps exact multiples (fps dividing 1 MHz) on their tick
  return static_cast<int64_t>(std::ceil(static_cast<double>(index) * 1e6 / fps - 1e-6));
}

std::unique_ptr<VideoRecorder> VideoRecorder::Create(const sim::Simulation& simulation,
                                                     const VideoOptions& options,
                                                     RenderError* error) {
  const auto start = Clock::now();
  const mjModel* m = simulation.plant().world().model();
  const mjData* d = simulation.plant().world().data();
  const FrameOptions& frame = options.frame;
  const double physics_rate_hz = static_cast<double>(simulation.plant().clock().rate_hz());
  if (!(frame.fps > 0.0) || frame.fps > physics_rate_hz) {
    *error = RenderError::Make(
        RenderFailure::kBadOptions,
        "--fps must be in (0, " + std::to_string(physics_rate_hz) + "] (the physics rate)");
    return nullptr;
  }
  const std::string size_problem =
      CheckFrameSize(m, frame.width, frame.height, !options.mp4_path.empty());
  if (!size_problem.empty()) {
    *error = RenderError::Make(RenderFailure::kBadOptions, size_problem);
    return nullptr;
  }
  if (options.mp4_path.empty() && options.png_dir.empty() && !options.allow_no_output) {
    *error =
        RenderError::Make(RenderFailure::kBadOptions, "no output: give an MP4 or a PNG folder");
    return nullptr;
  }
  // the folders of the outputs, as `tacsim run` makes its run folder
  const std::filesystem::path mp4_dir = std::filesystem::path(options.mp4_path).parent_path();
  for (const std::filesystem::path& dir : {std::filesystem::path(options.png_dir), mp4_dir}) {
    if (dir.empty()) continue;
    std::error_code code;
    std::filesystem::create_directories(dir, code);
    if (code) {
      *error = RenderError::Make(RenderFailure::kBadOptions,
                                 "cannot create " + dir.string() + ": " + code.message());
      return nullptr;
    }
  }

  std::unique_ptr<VideoRecorder> recorder(new VideoRecorder());
  recorder->options_ = options;
  std::string message;
  recorder->context_ = CreateOffscreenContext(options.backend, frame.width, frame.height, &message);
  if (!recorder->context_) {
    *error = RenderError::Make(
        RenderFailure::kUnavailable,
        std::string("no ") + ToString(options.backend) + " GL context: " + message);
    return nullptr;
  }
  recorder->renderer_ = SceneRenderer::Create(m, mjFB_OFFSCREEN, frame, &message);
  if (!recorder->renderer_) {
    *error = RenderError::Make(RenderFailure::kUnavailable, message);
    return nullptr;
  }
  if (options.compare_frame) {
    recorder->compare_renderer_ =
        SceneRenderer::Create(m, mjFB_OFFSCREEN, *options.compare_frame, &message);
    if (!recorder->compare_renderer_) {
      *error = RenderError::Make(RenderFailure::kUnavailable, message);
      return nullptr;
    }
    recorder->compare_pixels_.assign(static_cast<size_t>(frame.width) * frame.height * 3, 0);
  }
  if (!options.mp4_path.empty()) {
    recorder->ffmpeg_ =
        FfmpegPipe::Open(options.mp4_path, frame.width, frame.height, frame.fps, &message);
    if (!recorder->ffmpeg_) {
      *error = RenderError::Make(RenderFailure::kUnavailable, message);
      return nullptr;
    }
  }
  const int body = simulation.plant().world().ids().body;
  recorder->rig_ = std::make_unique<CameraRig>(
      ModelWall(m, d),
      Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]));
  if (options.free_camera) recorder->rig_->SetFree(*options.free_camera);
  recorder->pixels_.assign(static_cast<size_t>(frame.width) * frame.height * 3, 0);
  recorder->stats_.setup_s = SecondsSince(start);
  return recorder;
}

VideoRecorder::~VideoRecorder() {
  RenderError ignored;
  Close(&ignored);
}

std::string VideoRecorder::context_description() const {
  return context_ ? context_->Describe() : "none";
}

void VideoRecorder::OnTick(const sim::Simulation& simulation) {
  if (closed_ || !failure_.ok()) return;
  overlay_.OnTick(simulation);
  const int64_t t_us = simulation.plant().truth().t_us;
  if (t_us < FrameTimeMicros(next_frame_, options_.frame.fps)) return;
  RenderFrame(simulation);
  // a frame rate above the tick rate repeats the frame
  while (failure_.ok() && t_us >= FrameTimeMicros(next_frame_, options_.frame.fps)) {
    WriteFrame();
    ++next_frame_;
  }
}

void VideoRecorder::RenderFrame(const sim::Simulation& simulation) {
  const Truth& truth = simulation.plant().truth();
  const FrameOptions& frame = options_.frame;
  const mjrRect viewport{0, 0, frame.width, frame.height};
  const CameraPose camera =
      rig_->Update(frame.camera, truth.p_WB, 1e-6 * static_cast<double>(truth.t_us));
  mjData* d = simulation.plant().world().data();
  auto start = Clock::now();
  if (compare_renderer_) {
    // first, so the frame that is kept is the last one drawn into the buffer
    compare_renderer_->Render(viewport, d, camera, &overlay_);
    stats_.compare_scene_s += SecondsSince(start);
    start = Clock::now();
    compare_renderer_->ReadPixels(viewport, compare_pixels_.data());
    stats_.compare_read_s += SecondsSince(start);
    start = Clock::now();
  }
  renderer_->Render(viewport, d, camera, &overlay_);
  stats_.scene_s += SecondsSince(start);
  start = Clock::now();
  renderer_->ReadPixels(viewport, pixels_.data());
  stats_.read_s += SecondsSince(start);
}

void VideoRecorder::WriteFrame() {
  const auto start = Clock::now();
  if (ffmpeg_ && !ffmpeg_->Write(pixels_.data())) {
    failure_ = RenderError::Make(RenderFailure::kOutput,
                                 "ffmpeg stopped taking frames for " + options_.mp4_path);
  }
  if (failure_.ok() && !options_.png_dir.empty()) {
    std::string message;
    if (!WritePng(PngFramePath(options_.png_dir, next_frame_), pixels_.data(), options_.frame.width,
                  options_.frame.height, true, &message)) {
      failure_ = RenderError::Make(RenderFailure::kOutput, message);
    }
  }
  stats_.encode_s += SecondsSince(start);
  ++stats_.frames;
}

bool VideoRecorder::Close(RenderError* error) {
  if (!closed_) {
    closed_ = true;
    const auto start = Clock::now();
    std::string message;
    if (ffmpeg_ && !ffmpeg_->Close(&message) && failure_.ok()) {
      failure_ = RenderError::Make(RenderFailure::kOutput, message);
    }
    stats_.encode_s += SecondsSince(start);
  }
  *error = failure_;
  return failure_.ok();
}

}  // namespace tacsim::render
