// Integration: a short off-screen recording (OSMesa) of render_short.yaml: the MP4 has the right
// codec, size and frame count, frames are not blank, the drone visibly climbs, the MP4 is the
// right way up, and recording leaves the run bit-identical. Skipped when no OSMesa context can
// be made.
#include "render/video_recorder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "render/png_io.h"
#include "render_test_util.h"
#include "scenario/scenario_io.h"

namespace tacsim::render {
namespace {

namespace fs = std::filesystem;
using testing::ChangedPixelShare;
using testing::HaveProgram;
using testing::PixelStdDev;
using testing::RunCommand;

constexpr double kDuration_s = 1.5;
constexpr int kExpectedFrames = 45;  // frames at k / 30 s for k / 30 <= 1.499 s (last tick)
constexpr int kWidth = 640, kHeight = 480;

Scenario ShortScenario() {
  Scenario scenario =
      LoadScenarioFile(std::string(TACSIM_SOURCE_DIR) + "/tests/render/data/render_short.yaml");
  scenario.duration_s = kDuration_s;
  return scenario;
}

// what the one recording of the suite produced
struct Recording {
  RenderError create_error;
  RenderError close_error;
  bool closed = false;
  int64_t frames = 0;
  sim::RunResult result;
  std::string mp4;
  std::string png_dir;
};

class RecordedRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    recording_ = new Recording();
    // ctest runs every case as its own process, possibly in parallel: one folder per process
    const fs::path dir = fs::path(RENDER_TEST_OUT) / ("recorded_run_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    recording_->mp4 = (dir / "run.mp4").string();
    recording_->png_dir = (dir / "png").string();

    sim::Simulation simulation(ShortScenario());
    VideoOptions options;
    options.mp4_path = recording_->mp4;
    options.png_dir = recording_->png_dir;
    // a fixed camera beside the take-off point, no text (which changes every frame): frame
    // differences are then the drone's motion
    options.frame.camera = CameraMode::kFree;
    options.frame.text_panel = false;
    options.free_camera = LookAt(Eigen::Vector3d(1.6, 0.3, 0.9), Eigen::Vector3d(0.0, 0.3, 0.5));
    std::unique_ptr<VideoRecorder> recorder =
        VideoRecorder::Create(simulation, options, &recording_->create_error);
    if (!recorder) return;
    while (simulation.Step()) recorder->OnTick(simulation);
    recording_->result = simulation.Finish();
    recording_->closed = recorder->Close(&recording_->close_error);
    recording_->frames = recorder->frames_written();
  }
  static void TearDownTestSuite() {
    delete recording_;
    recording_ = nullptr;
  }
  void SetUp() override {
    if (recording_->create_error.kind == RenderFailure::kUnavailable) {
      GTEST_SKIP() << "no OSMesa context on this machine: " << recording_->create_error.message;
    }
    ASSERT_TRUE(recording_->create_error.ok()) << recording_->create_error.message;
  }

  static std::vector<unsigned char> PngFrame(int index) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%06d.png", index);
    std::vector<unsigned char> rgb;
    int width = 0, height = 0;
    std::string error;
    EXPECT_TRUE(
        ReadPng((fs::path(recording_->png_dir) / name).string(), &rgb, &width, &height, &error))
        << error;
    EXPECT_EQ(width, kWidth);
    EXPECT_EQ(height, kHeight);
    return rgb;
  }

  static Recording* recording_;
};

Recording* RecordedRun::recording_ = nullptr;

// (gtest_discover_tests runs every test in its own process, and each records once: few tests)
TEST_F(RecordedRun, WritesAnH264Mp4AndPngsWithOneFramePerPeriod) {
  EXPECT_TRUE(recording_->closed) << recording_->close_error.message;
  EXPECT_TRUE(recording_->result.ok) << recording_->result.failure;
  EXPECT_EQ(recording_->frames, kExpectedFrames);
  size_t pngs = 0;
  for (const auto& entry : fs::directory_iterator(recording_->png_dir)) {
    if (entry.path().extension() == ".png") ++pngs;
  }
  EXPECT_EQ(pngs, static_cast<size_t>(kExpectedFrames));

  if (!HaveProgram("ffprobe")) GTEST_SKIP() << "ffprobe not installed";
  std::string output;
  ASSERT_EQ(RunCommand("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                       "stream=codec_name,width,height,pix_fmt,nb_read_frames -of default=nw=1 '" +
                           recording_->mp4 + "'",
                       &output),
            0)
      << output;
  const auto values = testing::ParseKeyValues(output);
  EXPECT_EQ(values.at("codec_name"), "h264");
  EXPECT_EQ(values.at("width"), std::to_string(kWidth));
  EXPECT_EQ(values.at("height"), std::to_string(kHeight));
  EXPECT_EQ(values.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(values.at("nb_read_frames"), std::to_string(kExpectedFrames));
}

TEST_F(RecordedRun, FramesShowTheDroneClimbingTheRightWayUp) {
  for (int index : {0, kExpectedFrames / 2, kExpectedFrames - 1}) {
    EXPECT_GT(PixelStdDev(PngFrame(index)), 10.0) << "frame " << index << " is blank";
  }
  // the fixed camera sees the drone move: near the ground at 0.2 s, climbing at 1.47 s
  const std::vector<unsigned char> early = PngFrame(6);
  const std::vector<unsigned char> late = PngFrame(kExpectedFrames - 1);
  EXPECT_GT(ChangedPixelShare(early, late), 0.005);
  EXPECT_EQ(ChangedPixelShare(late, PngFrame(kExpectedFrames - 1)), 0.0);

  if (!HaveProgram("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed";
  const int index = 30;
  std::string decoded;
  ASSERT_EQ(RunCommand("ffmpeg -v error -i '" + recording_->mp4 + "' -vf 'select=eq(n\\," +
                           std::to_string(index) + ")' -frames:v 1 -f rawvideo -pix_fmt rgb24 -",
                       &decoded),
            0);
  ASSERT_EQ(decoded.size(), static_cast<size_t>(kWidth) * kHeight * 3);
  const std::vector<unsigned char> mp4(decoded.begin(), decoded.end());
  EXPECT_GT(PixelStdDev(mp4), 10.0) << "decoded MP4 frame is blank";
  const std::vector<unsigned char> png = PngFrame(index);
  // H.264 at yuv420p is lossy; an upside-down frame is far off
  double sum = 0.0;
  for (size_t i = 0; i < png.size(); ++i) sum += std::abs(int{png[i]} - int{mp4[i]});
  EXPECT_LT(sum / static_cast<double>(png.size()), 6.0) << "mean abs difference MP4 vs PNG";
  EXPECT_LT(ChangedPixelShare(png, mp4, 48), 0.02);
}

TEST_F(RecordedRun, RecordingDoesNotChangeTheRun) {
  sim::Simulation plain(ShortScenario());
  const sim::RunResult expected = plain.Run();
  const std::vector<metrics::LogRow>& a = expected.log;
  const std::vector<metrics::LogRow>& b = recording_->result.log;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].t_us, b[i].t_us) << "row " << i;
    ASSERT_EQ(a[i].p_WB, b[i].p_WB) << "row " << i;
    ASSERT_EQ(a[i].q_WB.coeffs(), b[i].q_WB.coeffs()) << "row " << i;
    ASSERT_EQ(a[i].p_WO, b[i].p_WO) << "row " << i;
    ASSERT_EQ(a[i].p_SO_est, b[i].p_SO_est) << "row " << i;
  }
}

TEST(VideoRecorderOptions, RejectsAFrameLargerThanTheOffscreenBuffer) {
  sim::Simulation simulation(ShortScenario());
  VideoOptions options;
  options.frame.width = 4096;
  options.allow_no_output = true;
  RenderError error;
  EXPECT_EQ(VideoRecorder::Create(simulation, options, &error), nullptr);
  EXPECT_EQ(error.kind, RenderFailure::kBadOptions);
  EXPECT_NE(error.message.find("offwidth"), std::string::npos) << error.message;
}

TEST(VideoRecorderOptions, RejectsAnOddSizeForH264AndAFrameRateAboveThePhysics) {
  sim::Simulation simulation(ShortScenario());
  VideoOptions options;
  options.mp4_path = std::string(RENDER_TEST_OUT) + "/never.mp4";
  options.frame.width = 641;
  RenderError error;
  EXPECT_EQ(VideoRecorder::Create(simulation, options, &error), nullptr);
  EXPECT_EQ(error.kind, RenderFailure::kBadOptions);
  options.frame.width = 640;
  options.frame.fps = 2000.0;
  EXPECT_EQ(VideoRecorder::Create(simulation, options, &error), nullptr);
  EXPECT_EQ(error.kind, RenderFailure::kBadOptions);
  EXPECT_FALSE(fs::exists(options.mp4_path));
}

// the last PNG frame of a 1.5 s recording of the side camera drawn with `frame` (fps 2)
std::vector<unsigned char> LastSideFrame(FrameOptions frame, const std::string& tag,
                                         RenderError* error) {
  const fs::path dir =
      fs::path(RENDER_TEST_OUT) / ("last_frame_" + std::to_string(::getpid()) + "_" + tag);
  fs::remove_all(dir);
  sim::Simulation simulation(ShortScenario());
  VideoOptions options;
  options.png_dir = dir.string();
  options.frame = frame;
  options.frame.fps = 2.0;
  std::unique_ptr<VideoRecorder> recorder = VideoRecorder::Create(simulation, options, error);
  if (!recorder) return {};
  while (simulation.Step()) recorder->OnTick(simulation);
  recorder->Close(error);
  std::vector<unsigned char> rgb;
  int width = 0, height = 0;
  std::string message;
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06d.png",
                static_cast<int>(recorder->frames_written() - 1));
  EXPECT_TRUE(ReadPng((dir / name).string(), &rgb, &width, &height, &message)) << message;
  return rgb;
}

std::vector<unsigned char> LastSideFrameWithGrid(double grid_m, RenderError* error) {
  FrameOptions frame;
  frame.floor_grid_m = grid_m;
  return LastSideFrame(frame, "grid_" + std::to_string(grid_m), error);
}

TEST(FloorGrid, TheFastDefaultLooksLikeTheModelsOwnGrid) {
  // the default draws the floor plane with 2 m quads instead of the model's 0.1 m (half the frame
  // time in llvmpipe); under directional lights a flat plane must look the same
  EXPECT_EQ(FrameOptions{}.floor_grid_m, 2.0) << "default floor grid [m]";
  EXPECT_EQ(PreviousDefaults(FrameOptions{}).floor_grid_m, 0.1) << "previous floor grid [m]";
  RenderError error;
  const std::vector<unsigned char> coarse = LastSideFrameWithGrid(2.0, &error);
  if (error.kind == RenderFailure::kUnavailable) GTEST_SKIP() << error.message;
  const std::vector<unsigned char> fine = LastSideFrameWithGrid(0.1, &error);
  ASSERT_EQ(coarse.size(), fine.size());
  ASSERT_GT(PixelStdDev(coarse), 10.0) << "the frame is not blank";
  EXPECT_LT(ChangedPixelShare(coarse, fine, 8), 0.005)
      << "share of pixels that differ by more than 8 levels between floor grids 2 m and 0.1 m";
}

TEST(GeomTessellation, TheFastDefaultLooksLikeTheModelsOwn) {
  // the default draws round geoms with 16 slices and 8 stacks instead of the model's 28 and 16
  // (half llvmpipe's scene time); at the frame's scale the vehicle must look the same
  EXPECT_EQ(FrameOptions{}.geom_slices, 16) << "default slices";
  EXPECT_EQ(FrameOptions{}.geom_stacks, 8) << "default stacks";
  EXPECT_EQ(PreviousDefaults(FrameOptions{}).geom_slices, 0) << "previous: the model's own";
  RenderError error;
  const std::vector<unsigned char> coarse = LastSideFrame(FrameOptions{}, "slices_16", &error);
  if (error.kind == RenderFailure::kUnavailable) GTEST_SKIP() << error.message;
  FrameOptions own;
  own.geom_slices = 0;
  own.geom_stacks = 0;
  const std::vector<unsigned char> fine = LastSideFrame(own, "slices_model", &error);
  ASSERT_EQ(coarse.size(), fine.size());
  ASSERT_GT(PixelStdDev(coarse), 10.0) << "the frame is not blank";
  const double changed = ChangedPixelShare(coarse, fine, 8);
  std::printf("geom tessellation 16/8 vs 28/16: %.5f of the pixels differ by more than 8\n",
              changed);
  EXPECT_LT(changed, 0.005)
      << "share of pixels that differ by more than 8 levels between 16/8 and 28/16 slices/stacks";
}

}  // namespace
}  // namespace tacsim::render
