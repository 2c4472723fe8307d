#pragma once
// Deliberate defects for the mutation check (scripts/mutation-check): realistic bugs that the
// test suite must catch, each switched on at run time by the TACSIM_TEST_DEFECT environment
// variable of the process (never by a scenario key, a command-line option or an onboard
// parameter), so the check needs no rebuild. One defect at a time; unset means none, and then
// every hook is a no-op and the code behaves bit for bit as without them.
//
// A hook sits where the bug would be written: in the onboard estimator or controller for the
// defects of their logic, in the simulation for wrong configuration or inputs, in the metrics or
// the command line for the testbed's own bugs. Each defect names the test that must kill it.

#include <string>
#include <vector>

namespace tacsim::core {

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
  kStalePhiSample,        ///< eq 3 rotates by the EE-IMU sample before the newest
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

}  // namespace tacsim::core
