// The hot loop allocates nothing after construction: count heap allocations (glibc malloc
// interposition, so operator new and Eigen's aligned malloc are both seen) around Update.

#include <gtest/gtest.h>

#include <cstddef>

#include "common/malloc_interposition.h"
#include "core/rotation.h"
#include "sensors/sensor_suite.h"
#include "synthetic_truth.h"
#if defined(TACSIM_COUNT_MALLOC)
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* ptr, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
}

namespace {
bool g_counting = false;
long g_allocations = 0;
}  // namespace

extern "C" {
void* malloc(size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(size_t count, size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_realloc(ptr, size);
}
void* memalign(size_t alignment, size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(size_t alignment, size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, size_t alignment, size_t size) {
  if (g_counting) ++g_allocations;
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
}
#endif

namespace tacsim::sensors {
namespace {

TEST(SensorSuiteAllocationTest, UpdateDoesNotAllocate) {
#if !defined(TACSIM_COUNT_MALLOC)
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#else
  SensorParams params;
  params.trackball.packet_clamp = true;
  params.trackball.max_speed_mps = 1.0;
  params.trackball.travel_noise_m_per_sqrtm = 1e-3;
  params.ee_imu.gyro_noise_density = 1e-3;
  params.mocap.latency_s = 0.02;
  params.mocap.position_noise_m = 1e-3;
  params.mocap.angle_noise_deg = 0.1;
  SensorSuite suite(params, testing::kPhysicsRateHz, 1);
  testing::RollingBall ball(testing::PlateOnWall(0.0, 0.1), 0.0095);
  Truth truth = testing::RestingTruth(testing::PlateOnWall(0.0, 0.1));
  SensorFaults faults;
  g_allocations = 0;
  g_counting = true;
  for (Tick tick = 0; tick < 20000; ++tick) {
    ball.Step(ball.WorldVelocity(0.1, 0.02));
    testing::SetTime(tick, &truth);
    truth.ball[0].q_PBall = ball.q_PBall();
    truth.ball[1].q_PBall = ball.q_PBall();
    truth.p_WB.x() = 1e-4 * static_cast<double>(tick);
    faults.joints.rotary_read_failure = tick % 7 == 0;
    faults.ee_imu.phi_bias_rad = 0.01;
    if (tick == 5000) suite.ZeroTrackballs();
    if (tick == 6000) suite.ZeroRotary(truth);
    suite.Update(truth, tick, faults);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations, 0) << "heap allocations during 20000 SensorSuite::Update calls";
  EXPECT_TRUE(suite.received().mocap_body);
#endif
}

}  // namespace
}  // namespace tacsim::sensors
