// Unit: path sampling and thinning into mjvScene geoms, the text panel. No GL context: an
// mjvScene is plain memory.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <string>

#include "render/render_options.h"
#include "render/run_overlay.h"
#include "render/scene_decorations.h"
#include "render/video_recorder.h"
#include "render/viewer.h"

namespace tacsim::render {
namespace {

constexpr char kXml[] = R"(<mujoco><worldbody><geom type="plane" size="1 1 .1"/></worldbody>
</mujoco>)";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

std::unique_ptr<mjModel, ModelDeleter> LoadModel() {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "m.xml", static_cast<int>(std::strlen(kXml)));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "m.xml")], kXml, std::strlen(kXml));
  char error[1000] = "";
  mjModel* m = mj_loadXML("m.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModel();
    ASSERT_NE(model_, nullptr);
    mjv_defaultScene(&scene_);
    mjv_makeScene(model_.get(), &scene_, 50);
  }
  void TearDown() override { mjv_freeScene(&scene_); }

  std::unique_ptr<mjModel, ModelDeleter> model_;
  mjvScene scene_;
};

std::vector<PathPoint> Line(int n, double step_m) {
  std::vector<PathPoint> path;
  for (int i = 0; i < n; ++i) path.push_back({Eigen::Vector3d(step_m * i, 0, 1), i == 0});
  return path;
}

constexpr float kRgba[4] = {0, 1, 0, 1};

TEST(PathTrace, SamplesAtTheSpacingAndBreaksSegments) {
  PathTrace trace(100, 0.01);
  for (int i = 0; i < 10; ++i) trace.Add(Eigen::Vector3d(0.001 * i, 0, 0), true);
  EXPECT_EQ(trace.points().size(), 1u) << "9 mm of motion at 10 mm spacing";
  trace.Add(Eigen::Vector3d(0.02, 0, 0), true);
  trace.Add(Eigen::Vector3d(0.03, 0, 0), false);
  trace.Add(Eigen::Vector3d(0.04, 0, 0), true);
  ASSERT_EQ(trace.points().size(), 3u);
  EXPECT_TRUE(trace.points()[0].starts_segment);
  EXPECT_FALSE(trace.points()[1].starts_segment);
  EXPECT_TRUE(trace.points()[2].starts_segment) << "after an inactive tick";
}

TEST(PathTrace, DropsPointsBeyondItsCapacity) {
  PathTrace trace(5, 0.001);
  for (int i = 0; i < 8; ++i) trace.Add(Eigen::Vector3d(0.01 * i, 0, 0), true);
  EXPECT_EQ(trace.points().size(), 5u);
  EXPECT_EQ(trace.dropped(), 3u);
}

TEST_F(SceneTest, PathBecomesOneCapsulePerSegment) {
  const int before = scene_.ngeom;
  EXPECT_EQ(AddPathGeoms(&scene_, Line(11, 0.01), Eigen::Vector3d::Zero(), 0.002, kRgba, 100), 10);
  EXPECT_EQ(scene_.ngeom, before + 10);
  EXPECT_EQ(scene_.geoms[before].type, mjGEOM_CAPSULE);
  EXPECT_EQ(scene_.geoms[before].category, mjCAT_DECOR);
}

TEST_F(SceneTest, LongPathIsThinnedToItsBudget) {
  const int added =
      AddPathGeoms(&scene_, Line(1001, 0.001), Eigen::Vector3d::Zero(), 0.002, kRgba, 20);
  EXPECT_LE(added, 20);
  EXPECT_GE(added, 15) << "thinned evenly, not cut short";
}

TEST_F(SceneTest, NeverWritesPastMaxgeom) {
  const int added =
      AddPathGeoms(&scene_, Line(1001, 0.001), Eigen::Vector3d::Zero(), 0.002, kRgba, 100000);
  EXPECT_EQ(scene_.ngeom, scene_.maxgeom);
  EXPECT_LE(added, scene_.maxgeom);
  EXPECT_FALSE(
      AddArrowGeom(&scene_, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 0.01, kRgba));
}

TEST_F(SceneTest, SegmentBreaksAreNotBridged) {
  std::vector<PathPoint> path = Line(4, 0.01);
  path[2].starts_segment = true;  // 0-1 and 2-3
  EXPECT_EQ(AddPathGeoms(&scene_, path, Eigen::Vector3d::Zero(), 0.002, kRgba, 100), 2);
}

TEST_F(SceneTest, ArrowIsAConnector) {
  EXPECT_TRUE(
      AddArrowGeom(&scene_, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0.2, 0), 0.01, kRgba));
  EXPECT_EQ(scene_.geoms[scene_.ngeom - 1].type, mjGEOM_ARROW);
  EXPECT_FALSE(AddArrowGeom(&scene_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.01, kRgba))
      << "an empty arrow is not drawn";
}

TEST(FormatStatus, ShowsStateJointsForceAndError) {
  OverlayStatus status;
  status.t_s = 17.25;
  status.state = control::MissionState::kFollow;
  status.d_m = -0.0076;
  status.theta_rad = 0.5 * M_PI / 180.0;
  status.ball_contact = true;
  status.normal_force_n = 3.4;
  status.odometry_valid = true;
  status.odometry_error_m = 0.0123;
  std::string titles, values;
  FormatStatus(status, &titles, &values);
  EXPECT_EQ(titles, "time\nstate\nd\ntheta\nnormal force\nodometry error");
  EXPECT_EQ(values, "17.25 s\nFOLLOW\n-7.6 mm\n0.50 deg\n3.40 N\n12.3 mm");
  status.ball_contact = false;
  status.odometry_valid = false;
  FormatStatus(status, &titles, &values);
  EXPECT_NE(values.find("no contact"), std::string::npos);
  EXPECT_EQ(values.substr(values.size() - 2), "\n-");
}

TEST(FrameTime, OneFrameEveryPeriodOfSimulatedTime) {
  EXPECT_EQ(FrameTimeMicros(0, 30.0), 0);
  EXPECT_EQ(FrameTimeMicros(1, 30.0), 33334);
  EXPECT_EQ(FrameTimeMicros(3, 30.0), 100000) << "exact multiples stay on their tick";
  EXPECT_EQ(FrameTimeMicros(25, 25.0), 1000000);
  // frames of a 1.5 s run at 1 kHz (last tick at 1.499 s): 45
  int frames = 0;
  while (FrameTimeMicros(frames, 30.0) <= 1499000) ++frames;
  EXPECT_EQ(frames, 45);
}

TEST(RenderOptions, NamesRoundTrip) {
  for (CameraMode mode :
       {CameraMode::kSide, CameraMode::kTop, CameraMode::kFollow, CameraMode::kFree}) {
    EXPECT_EQ(ParseCameraMode(ToString(mode)), mode);
  }
  EXPECT_EQ(ParseBackend("egl"), Backend::kEgl);
  EXPECT_EQ(ParseQuality("high"), Quality::kHigh);
  EXPECT_FALSE(ParseCameraMode("behind").has_value());
}

TEST(ViewerSpeed, DoublesAndHalvesWithinTheRange) {
  EXPECT_DOUBLE_EQ(NextSpeed(1.0, true), 2.0);
  EXPECT_DOUBLE_EQ(NextSpeed(1.0, false), 0.5);
  EXPECT_DOUBLE_EQ(NextSpeed(8.0, true), 8.0);
  EXPECT_DOUBLE_EQ(NextSpeed(0.125, false), 0.125);
}

}  // namespace
}  // namespace tacsim::render
