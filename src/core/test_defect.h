#pragma once
// Deliberate defects for the mutation check (scripts/mutation-check): realistic bugs that the
// test suite must catch. They exist only in a test build, configured with the CMake option
// TACSIM_TEST_DEFECTS=ON (scripts/setup does so for build/): there each is switched on at run
// time by the TACSIM_TEST_DEFECT environment variable of the process (never by a scenario key, a
// command-line option or an onboard parameter), so the check needs no rebuild. One defect at a
// time; unset means none, and then every hook is a no-op and the code behaves bit for bit as
// without them.
//
// In the default (shipped) build TestDefectActive() is a constexpr false and ActiveTestDefect()
// a constexpr kNone: the compiler removes every hook, nothing reads the environment, and the
// catalogue (test_defect.cc) is not compiled. This header is not installed.
//
// A hook sits where the bug would be written: in the onboard estimator or controller for the
// defects of their logic, in the simulation for wrong configuration or inputs, in the metrics or
// the command line for the testbed's own bugs. Each defect names the test that must kill it.

#include <string>
#include <vector>

#if defined(TACSIM_TEST_DEFECTS) && TACSIM_TEST_DEFECTS
#define TACSIM_TEST_DEFECT_HOOKS 1
#else
#define TACSIM_TEST_DEFECT_HOOKS 0
#endif

namespace tacsim::core {

/// Whether this build holds the defect hooks (CMake option TACSIM_TEST_DEFECTS).
inline constexpr bool kTestDefectHooks = TACSIM_TEST_DEFECT_HOOKS != 0;

enum class TestDefect {
  kNone,
  // estimator configuration and inputs (applied by the simulation)
  kThetaSign,          ///< the joint angle theta reaches eqs 1 and 5 with the wrong sign
  kKScale5Pct,         ///< trackball constant 5 % too large
  kPhiOffset2Deg,      ///< EE-IMU heading 2 deg off
  kKOff2Pct,           ///< trackball constant 2 % too large (the paper calibrates 4 %)
  kHeadingOffset1Deg,  ///< EE-IMU heading 1 deg off (the paper calibrates ~1 deg)
  // estimator logic
  kMedianWindowIgnored,   ///< the increment median filter runs with window 1 whatever is set
  kTrackballAxesSwapped,  ///< the sensor's x and z counts trade places in eq 2
  kStalePhiSample,        ///< eq 3 rotates by the heading held at the previous trackball sample
  kIkTiltDropped,         ///< eq 5 rotates the arm by Rz(-theta) only, ignoring ik_use_tilt
  // controller logic
  kContactDetectionLate,  ///< stable contact declared 0.5 s after the documented hold
  kContactLossIgnored,    ///< the contact detector never reports a loss
  kDistancePidSign,       ///< the spring PID pushes the setpoint the wrong way
  kYawAlignerSign,        ///< the 2-point yaw controller turns away from the wall
  // sensor models and faults
  kTrackballRemainderDropped,  ///< sub-count travel of each physics step is thrown away
  kTickLossEffectDisabled,     ///< tick_loss flags its hits but the counts still arrive
  kSampleDropEffectDisabled,   ///< sample_drop flags its hits but the samples still arrive
  kSlipNotInjected,            ///< a slip window never takes the ball's traction away
  // metrics and the command line
  kCoverageThreshold2p5mm,  ///< coverage counts compression from 2.5 mm instead of 1 mm
  kSeedIgnored,             ///< `tacsim run --seed N` keeps the scenario's seed
};

#if TACSIM_TEST_DEFECT_HOOKS

struct TestDefectInfo {
  TestDefect defect;
  const char* name;    ///< the TACSIM_TEST_DEFECT value
  const char* effect;  ///< what goes wrong
  const char* killer;  ///< the ctest test that must fail with it
};

/// Every defect but kNone, in declaration order.
const std::vector<TestDefectInfo>& TestDefectCatalogue();

/// The defect named by TACSIM_TEST_DEFECT, read once per process (kNone when unset or empty).
/// An unknown name prints the valid ones and aborts: a misspelt defect must not pass for a
/// defect the suite misses.
TestDefect ActiveTestDefect();

/// The catalogue's name of `defect` ("none" for kNone).
std::string TestDefectName(TestDefect defect);

inline bool TestDefectActive(TestDefect defect) { return ActiveTestDefect() == defect; }

#else  // the shipped build: no defect can be active, every hook folds away at compile time

constexpr TestDefect ActiveTestDefect() { return TestDefect::kNone; }

constexpr bool TestDefectActive(TestDefect /*defect*/) { return false; }

#endif

}  // namespace tacsim::core
