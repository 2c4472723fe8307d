#include "sim/estimator_defects.h"

#include "core/test_defect.h"

namespace tacsim::sim {

estimator::EstimatorParams DefectiveEstimatorParams(const estimator::EstimatorParams& params) {
  using core::TestDefect;
  estimator::EstimatorParams broken = params;
  switch (core::ActiveTestDefect()) {
    case TestDefect::kKScale5Pct:
      broken.k_scale *= 1.05;
      break;
    case TestDefect::kKOff2Pct:
      broken.k_scale *= 1.02;
      break;
    case TestDefect::kPhiOffset2Deg:
      broken.phi_offset_deg += 2.0;
      break;
    case TestDefect::kHeadingOffset1Deg:
      broken.phi_offset_deg += 1.0;
      break;
    default:
      break;
  }
  return broken;
}

}  // namespace tacsim::sim
