// The whole tick loop allocates nothing after initialisation (docs/architecture.md, "One tick";
// drake's simulator_limit_malloc_test): 10 000 Simulation::Step calls in contact, with every
// component on (sensors, estimator, planner, flight controller, faults with window transitions,
// physics faults and logging), must not touch the heap.
//
// Three counters, active only inside the measured window:
// - this binary replaces the global operator new / delete (C++ allocations anywhere, incl. the
//   libraries and std::string / std::vector growth);
// - glibc malloc, calloc, realloc and the aligned variants are interposed (C allocations: MuJoCo's
//   mju_malloc, Eigen's aligned_malloc);
// - Eigen's own guard, EIGEN_RUNTIME_NO_MALLOC with set_is_malloc_allowed(false). It only checks
//   Eigen code compiled with the define, i.e. this translation unit (the tacsim libraries are
//   compiled without it), so it is a weak extra; the malloc hook is what sees the libraries'
//   Eigen allocations. eigen_assert is redefined so the guard also works under NDEBUG (Release).
//
// To find an allocation: `gdb --args loop_alloc_tests`, `break CountAllocation`, `run`, `bt`.

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <new>

namespace {
bool g_counting = false;
long g_new_calls = 0;
long g_malloc_calls = 0;
long g_eigen_violations = 0;

// a breakpoint target for gdb (see the header comment)
__attribute__((noinline)) void CountAllocation(long* counter) {
  ++*counter;
  asm volatile("" ::: "memory");  // keep the call
}
}  // namespace

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)             \
  do {                              \
    if (!(x)) ++g_eigen_violations; \
  } while (false)

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

#include "common/malloc_interposition.h"
#include "scenario/scenario_io.h"
#include "sim/simulation.h"
#if defined(TACSIM_COUNT_MALLOC)
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* ptr, size_t size);
void* __libc_memalign(size_t alignment, size_t size);

void* malloc(size_t size) {
  if (g_counting) CountAllocation(&g_malloc_calls);
  return __libc_malloc(size);
}
void* calloc(size_t count, size_t size) {
  if (g_counting) CountAllocation(&g_malloc_calls);
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, size_t size) {
  if (g_counting) CountAllocation(&g_malloc_calls);
  return __libc_realloc(ptr, size);
}
void* memalign(size_t alignment, size_t size) {
  if (g_counting) CountAllocation(&g_malloc_calls);
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(size_t alignment, size_t size) {
  if (g_counting) CountAllocation(&g_malloc_calls);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, size_t alignment, size_t size) {
  if (g_counting) CountAllocation(&g_malloc_calls);
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
}

// operator new goes to __libc_malloc directly, so each C++ allocation is counted once, here
void* operator new(std::size_t size) {
  if (g_counting) CountAllocation(&g_new_calls);
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (g_counting) CountAllocation(&g_new_calls);
  return __libc_malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return ::operator new(size, tag);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace tacsim::sim {
namespace {

constexpr int kMeasuredTicks = 10000;

// a 2 m line (20 s of path at 0.1 m/s; FOLLOW starts near 17.7 s), with every fault kind whose
// code runs per tick: probability faults the whole run, and a slip, a sensor-bias and a
// contact-loss window that open and close inside the measured window (fault events, mission
// events LOST_CONTACT and back)
constexpr char kScenario[] = R"(name: loop_alloc
seed: 3
duration_s: 120
mission:
  trajectory: {type: line, length_m: 2.0, speed_mps: 0.1}
faults:
  - {type: tick_loss, probability: 0.02}
  - {type: sample_drop, probability: 0.05}
  - {type: encoder_read_failure, probability: 0.02}
  - {type: slip, start_s: 19.0, end_s: 20.5, severity: 0.5}
  - {type: sensor_bias, start_s: 19.5, end_s: 22.0, phi_bias_deg: 1.0, k_scale_error: 0.02}
  - {type: contact_loss, start_s: 23.0, end_s: 24.0, push_force_n: 6.0}
)";

struct WindowCounts {
  long new_calls = 0;
  long malloc_calls = 0;
  long eigen_violations = 0;
};

void StartCounting() {
  g_new_calls = g_malloc_calls = g_eigen_violations = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  g_counting = true;
}

WindowCounts StopCounting() {
  g_counting = false;
  Eigen::internal::set_is_malloc_allowed(true);
  return {g_new_calls, g_malloc_calls, g_eigen_violations};
}

TEST(LoopAllocationTest, TenThousandTicksInContactAllocateNothing) {
#ifndef TACSIM_COUNT_MALLOC
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#else
  // self-check: each counter sees its kind of allocation
  StartCounting();
  delete new int(1);
  void* volatile probe = std::malloc(16);
  std::free(probe);
  const WindowCounts probe_counts = StopCounting();
  ASSERT_EQ(probe_counts.new_calls, 1) << "operator new calls counted by the probe";
  ASSERT_EQ(probe_counts.malloc_calls, 1) << "malloc calls counted by the probe";
  StartCounting();
  {
    Eigen::VectorXd dynamic(8);  // a heap vector in this translation unit
    dynamic.setZero();
  }
  const WindowCounts eigen_probe_counts = StopCounting();
  ASSERT_GE(eigen_probe_counts.eigen_violations, 1) << "Eigen allocations seen by the Eigen guard";
  ASSERT_GE(eigen_probe_counts.malloc_calls, 1) << "Eigen allocations seen by the malloc hook";

  Simulation simulation(LoadScenarioString(kScenario, "loop_alloc.yaml"));
  while (simulation.Step() && simulation.mission_output().state != control::MissionState::kFollow) {
  }
  ASSERT_EQ(simulation.mission_output().state, control::MissionState::kFollow)
      << "mission state before the measured window (the path must run)";
  const double t_window_start_s = 1e-6 * static_cast<double>(simulation.plant().truth().t_us);

  int ticks = 0;
  int ticks_in_contact = 0;
  StartCounting();
  for (; ticks < kMeasuredTicks && simulation.Step(); ++ticks) {
    if (simulation.plant().truth().ball[0].in_contact) ++ticks_in_contact;
  }
  const WindowCounts counts = StopCounting();
  const double t_window_end_s = 1e-6 * static_cast<double>(simulation.plant().truth().t_us);

  ASSERT_EQ(ticks, kMeasuredTicks) << "ticks run in the window (the run ended early)";
  EXPECT_EQ(counts.new_calls, 0) << "operator new calls in " << ticks << " ticks";
  EXPECT_EQ(counts.malloc_calls, 0) << "malloc-family calls in " << ticks << " ticks";
  EXPECT_EQ(counts.eigen_violations, 0) << "Eigen heap allocations (EIGEN_RUNTIME_NO_MALLOC)";
  EXPECT_GT(ticks_in_contact, kMeasuredTicks / 2) << "ticks with the sensing ball on the wall";

  // the window did exercise the event paths: fault windows and the contact loss
  const RunResult result = simulation.Finish();
  EXPECT_TRUE(result.ok) << "run failure: " << result.failure;
  int fault_events = 0, lost_contact_events = 0;
  for (const RunEvent& event : result.events) {
    const double t_s = 1e-6 * static_cast<double>(event.t_us);
    if (t_s < t_window_start_s || t_s > t_window_end_s) continue;
    if (event.type == "fault_start" || event.type == "fault_stop") ++fault_events;
    if (event.type == "contact_lost") ++lost_contact_events;
  }
  EXPECT_GE(fault_events, 6) << "fault start/stop events inside the window (slip, bias, push)";
  EXPECT_GE(lost_contact_events, 1) << "contact_lost events inside the window";
  EXPECT_GT(result.log.size(), 100u) << "log rows (logging was on)";
#endif
}

}  // namespace
}  // namespace tacsim::sim
