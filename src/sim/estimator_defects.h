#pragma once
// The test defects (core/test_defect.h) that are wrong estimator configuration or inputs: the
// simulation hands the estimator a changed configuration or changed joint samples, so the
// estimator and its parameters know nothing of them. With no defect active (always so in a build
// without TACSIM_TEST_DEFECTS) both functions return their argument unchanged.

#include "core/samples.h"
#include "estimator/estimator_params.h"

namespace tacsim::sim {

/// The estimator configuration as a defective integration would set it up.
estimator::EstimatorParams DefectiveEstimatorParams(const estimator::EstimatorParams& params);

/// True when DefectiveJoints changes the samples (the simulation then copies them for the stack).
bool JointsDefective();

/// The joint sample as a defective integration would deliver it.
JointSample DefectiveJoints(const JointSample& sample);

}  // namespace tacsim::sim
