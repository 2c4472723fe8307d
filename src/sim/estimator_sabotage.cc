#include "sim/estimator_sabotage.h"

namespace tacsim::sim {

estimator::EstimatorParams SabotagedParams(const estimator::EstimatorParams& params,
                                           EstimatorSabotage sabotage) {
  estimator::EstimatorParams broken = params;
  if (sabotage == EstimatorSabotage::kKScale5Pct) broken.k_scale *= 1.05;
  if (sabotage == EstimatorSabotage::kPhiOffset2Deg) broken.phi_offset_deg += 2.0;
  if (sabotage == EstimatorSabotage::kKScale2Pct) broken.k_scale *= 1.02;
  if (sabotage == EstimatorSabotage::kPhiOffset1Deg) broken.phi_offset_deg += 1.0;
  return broken;
}

}  // namespace tacsim::sim
