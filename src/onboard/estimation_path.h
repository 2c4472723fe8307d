#pragma once
// The stack's estimation path: the tactile odometry (paper eqs 1-7) fed with the newest samples
// of a tick, started and stopped at the contact transitions. The flight stack runs it closed
// loop (the mission decides the transitions); `tacsim replay` runs it open loop on a log (the
// log's mission states decide them), so both estimate with the same calls in the same order.

#include "core/samples.h"
#include "estimator/estimator_output.h"
#include "estimator/estimator_params.h"
#include "estimator/tactile_odometry.h"

namespace tacsim::onboard {

class EstimationPath {
 public:
  /// @throws std::invalid_argument for invalid params (TactileOdometry's message).
  explicit EstimationPath(const estimator::EstimatorParams& params);

  /// The joint, EE-attitude and body-attitude samples that are new this tick (before the planner).
  void OnSamples(const SensorReadings& latest, const SensorFlags& fresh) noexcept;
  /// The first stable contact, or a regained one: the odometry integrates from here.
  void OnContactStarted(int64_t t_us) noexcept;
  /// A lost contact: the odometry holds its estimate.
  void OnContactStopped(int64_t t_us) noexcept;
  /// A new trackball sample (both balls, one driver poll): the tick's estimate. Returns
  /// estimate->valid.
  bool OnTrackballs(const SensorReadings& latest, estimator::EstimatorOutput* estimate) noexcept;

  const estimator::EstimatorOutput& estimate() const { return odometry_.output(); }

 private:
  estimator::TactileOdometry odometry_;
};

}  // namespace tacsim::onboard
