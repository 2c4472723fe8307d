#pragma once
// The test defects (core/test_defect.h) that are wrong estimator configuration: the simulation
// hands the flight stack a changed configuration, so the estimator and its parameters know
// nothing of them (the wrong joint sign is applied where the estimation path takes its joints).
// With no defect active (always so in a build without TACSIM_TEST_DEFECTS) it returns its
// argument unchanged.

#include "estimator/estimator_params.h"

namespace tacsim::sim {

/// The estimator configuration as a defective integration would set it up.
estimator::EstimatorParams DefectiveEstimatorParams(const estimator::EstimatorParams& params);

}  // namespace tacsim::sim
