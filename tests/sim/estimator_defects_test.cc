// The mutation check's estimator-configuration defects live in the simulator, not in the
// estimator: without TACSIM_TEST_DEFECT it hands the estimator exactly what it was given.
// (Under scripts/mutation-check with one of them active this test fails too, as it should.)

#include "sim/estimator_defects.h"

#include <gtest/gtest.h>

namespace tacsim::sim {
namespace {

TEST(EstimatorDefects, WithoutADefectParamsAreUnchanged) {
  estimator::EstimatorParams params;
  params.k_scale = 1.04;
  params.phi_offset_deg = 1.0;
  const estimator::EstimatorParams same = DefectiveEstimatorParams(params);
  EXPECT_EQ(same.k_scale, params.k_scale) << "k_scale";
  EXPECT_EQ(same.phi_offset_deg, params.phi_offset_deg) << "phi_offset_deg";
  EXPECT_EQ(same.median_window, params.median_window) << "median_window";
}

}  // namespace
}  // namespace tacsim::sim
