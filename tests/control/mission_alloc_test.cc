// The planner tick allocates nothing (docs/architecture.md: "The loop allocates nothing after
// initialisation"). This file replaces the global operator new/delete of the test binary with
// counting versions that forward to malloc/free.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "control/mission.h"
#include "core/rotation.h"
#include "mission_fake_world.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace tacsim::control {
namespace {

TEST(MissionAllocationTest, StepAllocatesNothingOverAWholeFlight) {
  MissionParams params;
  params.distance_control = false;
  params.trajectory.type = "rectangle";
  params.trajectory.length_m = 0.2;
  params.trajectory.height_m = 0.1;
  const EeGeometry geometry;
  const Eigen::Vector3d start(0.0, 0.0, 0.16);
  test::FakeWorld world(geometry, 5.0 * kDegToRad, Eigen::Vector2d(0.0, 2.0), start, kPi);
  Mission mission(params, geometry);
  mission.Reset(MakeApproachSetup(params, geometry, start, kPi, Eigen::Vector2d(0.0, 2.0), 0.0),
                world.Sense(0));
  long during_steps = 0;
  int ticks = 0;
  for (int64_t t = 50000; t < 200'000'000 && !mission.done(); t += 50000, ++ticks) {
    const MissionInputs in = world.Sense(t);
    const long before = g_allocations.load();
    const MissionOutput out = mission.Step(in);
    during_steps += g_allocations.load() - before;
    world.Apply(out);
  }
  EXPECT_TRUE(mission.done()) << "flight did not finish in " << ticks << " ticks";
  EXPECT_EQ(during_steps, 0) << "heap allocations inside Mission::Step";
}

}  // namespace
}  // namespace tacsim::control
