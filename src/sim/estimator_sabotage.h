#pragma once
// Deliberate estimator defects for the regression suite's self-test (ctest -L regression shows
// that the suite fails on each). A test switch of the simulator, not of the onboard software:
// the estimator and its parameters know nothing of it; the simulation hands the estimator a
// changed configuration or changed inputs. Never a scenario key: only the
// TACSIM_TEST_BREAK_ESTIMATOR environment variable of `tacsim run` sets it
// (src/app/test_switches.h).

#include "core/samples.h"
#include "estimator/estimator_params.h"

namespace tacsim::sim {

enum class EstimatorSabotage {
  kNone,
  kThetaSign,      ///< eqs 1 and 5 with the wrong sign of theta (the authors' code convention)
  kKScale5Pct,     ///< trackball constant 5 % too large
  kPhiOffset2Deg,  ///< EE-IMU heading off by 2 deg
  kKScale2Pct,     ///< trackball constant 2 % too large (the size the pooled bands must catch)
  kPhiOffset1Deg   ///< EE-IMU heading off by 1 deg (likewise)
};

/// The estimator configuration the broken estimator runs with (`params` itself for kNone).
estimator::EstimatorParams SabotagedParams(const estimator::EstimatorParams& params,
                                           EstimatorSabotage sabotage);

/// The joint sample as the broken estimator receives it (`sample` itself for kNone).
inline JointSample SabotagedJoints(const JointSample& sample, EstimatorSabotage sabotage) {
  if (sabotage != EstimatorSabotage::kThetaSign) return sample;
  JointSample flipped = sample;
  flipped.theta_rad = -sample.theta_rad;
  flipped.theta_vel_radps = -sample.theta_vel_radps;
  return flipped;
}

}  // namespace tacsim::sim
