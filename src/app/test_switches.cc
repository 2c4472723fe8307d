#include "app/test_switches.h"

#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

namespace tacsim::app {

sim::EstimatorSabotage EstimatorSabotageFromEnvironment() {
  const char* value = std::getenv("TACSIM_TEST_BREAK_ESTIMATOR");
  if (value == nullptr || *value == '\0') return sim::EstimatorSabotage::kNone;
  const std::string name = value;
  sim::EstimatorSabotage sabotage;
  if (name == "theta_sign") {
    sabotage = sim::EstimatorSabotage::kThetaSign;
  } else if (name == "k_scale_5pct") {
    sabotage = sim::EstimatorSabotage::kKScale5Pct;
  } else if (name == "phi_offset_2deg") {
    sabotage = sim::EstimatorSabotage::kPhiOffset2Deg;
  } else if (name == "k_scale_2pct") {
    sabotage = sim::EstimatorSabotage::kKScale2Pct;
  } else if (name == "phi_offset_1deg") {
    sabotage = sim::EstimatorSabotage::kPhiOffset1Deg;
  } else {
    throw std::invalid_argument("TACSIM_TEST_BREAK_ESTIMATOR: unknown value '" + name +
                                "'; valid values: theta_sign, k_scale_5pct, phi_offset_2deg, "
                                "k_scale_2pct, phi_offset_1deg");
  }
  std::cerr << "tacsim: warning: TACSIM_TEST_BREAK_ESTIMATOR=" << name
            << ": the estimator is broken on purpose (regression self-test)\n";
  return sabotage;
}

}  // namespace tacsim::app
