// The hot path (sample callbacks, contact edges, OnTrackball) must not touch the heap. malloc is
// interposed (glibc) to count calls while a guard is active; operator new ends in malloc too.

#include <gtest/gtest.h>

#include <cstddef>

#include "common/malloc_interposition.h"
#include "estimator/tactile_inertial_filter.h"
#include "odometry_rig.h"
#if defined(TACSIM_COUNT_MALLOC)
extern "C" void* __libc_malloc(size_t size);
extern "C" void* __libc_calloc(size_t n, size_t size);
extern "C" void* __libc_realloc(void* ptr, size_t size);

namespace {
bool g_counting = false;
long g_allocations = 0;
}  // namespace

extern "C" void* malloc(size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_malloc(size);
}
extern "C" void* calloc(size_t n, size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* ptr, size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_realloc(ptr, size);
}
#endif

namespace tacsim::estimator {
namespace {

using odometry_test::kDeg;
using odometry_test::OdometryRig;

TEST(OdometryNoAllocTest, HotPathDoesNotAllocate) {
#ifndef TACSIM_COUNT_MALLOC
  GTEST_SKIP() << "malloc counting needs glibc without sanitizers";
#else
  EstimatorParams params;
  params.median_window = 5;
  OdometryRig rig(params);  // construction may allocate (the params' string)
  AttitudeSample attitude;
  JointSample joints;
  TrackballSample ball;
  EstimatorOutput out;

  // self-check: the counter sees a heap allocation
  g_counting = true;
  void* volatile probe = malloc(16);
  g_counting = false;
  free(probe);
  ASSERT_EQ(g_allocations, 1) << "allocations counted by the probe";
  g_allocations = 0;

  g_counting = true;
  for (int i = 0; i < 400; ++i) {
    const int64_t t_us = 50000 * i;
    attitude.t_us = t_us;
    attitude.phi_rad = 0.2 * kDeg * i;
    attitude.theta_rad = 0.01;
    joints.t_us = t_us;
    joints.d_m = -0.003;
    joints.theta_rad = 0.05;
    rig.odometry.OnEeAttitude(attitude);
    rig.odometry.OnBodyAttitude(attitude);
    rig.odometry.OnJoints(joints);
    ball.t_us = t_us;
    ball.counts_x += 30;
    ball.counts_z -= 7;
    rig.odometry.OnTrackball(ball, &out);
    if (i == 10) rig.odometry.StartContact(t_us);
    if (i == 200) rig.odometry.StopContact(t_us);
    if (i == 250) rig.odometry.StartContact(t_us);
  }
  rig.odometry.Reset();
  g_counting = false;
  EXPECT_EQ(g_allocations, 0) << "heap allocations in 400 hot-path cycles";
  EXPECT_GT(out.p_SO.norm(), 0.0) << "|p_SO| (the loop did integrate)";
#endif
}

TEST(OdometryNoAllocTest, DualBallHotPathDoesNotAllocate) {
#ifndef TACSIM_COUNT_MALLOC
  GTEST_SKIP() << "malloc counting needs glibc without sanitizers";
#else
  EstimatorParams params;
  params.median_window = 3;
  params.fusion = "dual_ball";
  TactileOdometry odometry(params);
  AttitudeSample attitude;
  JointSample joints;
  TrackballSample x19, x13;
  EstimatorOutput out;
  int flagged = 0;
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 400; ++i) {
    const int64_t t_us = 50000 * i;
    attitude.t_us = t_us;
    attitude.phi_rad = 0.2 * kDeg * i;
    joints.t_us = t_us;
    odometry.OnEeAttitude(attitude);
    odometry.OnJoints(joints);
    x19.t_us = x13.t_us = t_us;
    if (i % 4 >= 2) x19.counts_x += 30;  // the X19 slips half the time
    x13.counts_x += 31;
    odometry.OnTrackballs(x19, x13, &out);
    flagged += out.slip != SlipFlag::kNone ? 1 : 0;
    if (i == 10) odometry.StartContact(t_us);
    if (i == 200) odometry.StopContact(t_us);
    if (i == 250) odometry.StartContact(t_us);
  }
  odometry.Reset();
  g_counting = false;
  EXPECT_EQ(g_allocations, 0) << "heap allocations in 400 dual-ball hot-path cycles";
  EXPECT_GT(flagged, 100) << "flagged samples (the detector did run)";
#endif
}

TEST(OdometryNoAllocTest, TactileInertialFilterDoesNotAllocate) {
#ifndef TACSIM_COUNT_MALLOC
  GTEST_SKIP() << "malloc counting needs glibc without sanitizers";
#else
  TactileInertialFilter filter(TactileInertialParams{}, EeGeometry{});
  ImuSample imu;
  imu.accel_mps2 = Eigen::Vector3d(0.0, 0.0, 9.81);
  AttitudeSample attitude;
  JointSample joints;
  joints.d_m = -0.003;
  g_allocations = 0;
  g_counting = true;
  filter.Start(WallFrameInW{}, InitialBodyState{}, attitude);
  for (int i = 1; i <= 5000; ++i) {  // 10 s at 500 Hz, wall fixes 20 Hz, joints 25 Hz
    imu.t_us = attitude.t_us = 2000 * i;
    filter.OnImu(imu, attitude);
    if (i % 25 == 0) filter.OnWallFix(imu.t_us - 50000, Eigen::Vector3d(0.001 * i, 0.46, 0.0));
    if (i % 20 == 0) {
      joints.t_us = imu.t_us;
      filter.OnJointsInContact(joints);
    }
  }
  const int64_t wall_fixes = filter.estimate().wall_fixes;
  filter.Reset();
  g_counting = false;
  EXPECT_EQ(g_allocations, 0) << "heap allocations in 10 s of tactile-inertial filtering";
  EXPECT_EQ(wall_fixes, 200) << "wall fixes used (the filter did run)";
#endif
}

TEST(OdometryNoAllocTest, WindowMeanPairingHotPathDoesNotAllocate) {
#ifndef TACSIM_COUNT_MALLOC
  GTEST_SKIP() << "malloc counting needs glibc without sanitizers";
#else
  EstimatorParams params;
  params.median_window = 3;
  params.tilt_compensation = true;
  params.attitude_pairing = "window_mean";
  TactileOdometry odometry(params);
  AttitudeSample attitude;
  JointSample joints;
  TrackballSample ball;
  EstimatorOutput out;
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 400; ++i) {
    const int64_t t_us = 50000 * i;
    // the EE attitude at 250 Hz: 12 samples per trackball window
    for (int j = 1; j <= 12; ++j) {
      attitude.t_us = t_us - 50000 + 4000 * j;
      attitude.phi_rad = 0.2 * kDeg * i + 0.01 * kDeg * j;
      attitude.theta_rad = 0.05;
      odometry.OnEeAttitude(attitude);
    }
    joints.t_us = t_us;
    odometry.OnJoints(joints);
    ball.t_us = t_us;
    ball.counts_x += 30;
    odometry.OnTrackball(ball, &out);
    if (i == 10) odometry.StartContact(t_us);
    if (i == 200) odometry.StopContact(t_us);
    if (i == 250) odometry.StartContact(t_us);
  }
  odometry.Reset();
  g_counting = false;
  EXPECT_EQ(g_allocations, 0) << "heap allocations in 400 window_mean hot-path cycles";
  EXPECT_GT(out.p_SO.norm(), 0.0) << "|p_SO| (the loop did integrate)";
#endif
}

}  // namespace
}  // namespace tacsim::estimator
