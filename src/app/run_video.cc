#include "app/run_video.h"

#include <utility>

#include "app/render_common.h"

#if TACSIM_HAVE_RENDER
#include "render/video_recorder.h"
#endif

namespace tacsim::app {
namespace {

#if TACSIM_HAVE_RENDER
class RecorderVideo final : public RunVideo {
 public:
  explicit RecorderVideo(std::unique_ptr<render::VideoRecorder> recorder)
      : recorder_(std::move(recorder)) {}
  void OnTick(const sim::Simulation& simulation) override { recorder_->OnTick(simulation); }
  bool Finish(std::string* message) override {
    render::RenderError error;
    if (recorder_->Close(&error)) return true;
    *message = error.message;
    return false;
  }

 private:
  std::unique_ptr<render::VideoRecorder> recorder_;
};
#endif

}  // namespace

std::unique_ptr<RunVideo> StartRunVideo(const sim::Simulation& simulation, const std::string& path,
                                        std::string* message, int* exit_code) {
#if TACSIM_HAVE_RENDER
  render::VideoOptions options;
  options.mp4_path = path;
  render::RenderError error;
  std::unique_ptr<render::VideoRecorder> recorder =
      render::VideoRecorder::Create(simulation, options, &error);
  if (!recorder) {
    *message = (error.kind == render::RenderFailure::kUnavailable ? "rendering skipped: " : "") +
               error.message;
    *exit_code = error.kind == render::RenderFailure::kUnavailable ? kExitRenderUnavailable : 2;
    return nullptr;
  }
  return std::make_unique<RecorderVideo>(std::move(recorder));
#else
  (void)simulation;
  (void)path;
  *message = "rendering skipped: tacsim was built without rendering (TACSIM_BUILD_RENDER=OFF)";
  *exit_code = kExitRenderUnavailable;
  return nullptr;
#endif
}

}  // namespace tacsim::app
