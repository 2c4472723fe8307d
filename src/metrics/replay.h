#pragma once
// Re-runs the flight stack's estimation path (onboard/estimation_path.h) open loop on logged
// sensor samples, with the calls the stack makes in a tick, so a log can be re-estimated with other
// parameters (calibration, reports) or a recorded flight can be scored with the same code.

#include <string>
#include <vector>

#include "estimator/estimator_params.h"
#include "metrics/contact_phase.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

/// Per row, in order: OnJoints(the row's joint sample), OnEeAttitude(phi, theta), every contact
/// transition stamped at or before the row's time (StartContact / StopContact), then
/// OnTrackball(the row's cumulative counts). Returns a copy of `rows` whose est_valid, est_p_SO,
/// est_p_SB and est_gamma_SB are the new estimate; everything else is unchanged.
/// With tilt_source = body_imu eq 1 needs the body attitude, which log.csv does not hold: the
/// replay then uses the EE attitude and sets *warning. With attitude_pairing = window_mean the
/// log's one EE attitude per row is the whole window (= held), which also sets *warning.
/// @throws std::invalid_argument for invalid params (TactileOdometry's message).
std::vector<LogRow> ReplayEstimator(const std::vector<LogRow>& rows,
                                    const estimator::EstimatorParams& params,
                                    const std::vector<ContactTransition>& transitions,
                                    std::string* warning = nullptr);

/// Rows that differ between `a` and `b` in est_valid or in the bits of est_p_SO, est_p_SB or
/// est_gamma_SB (a.size() != b.size() counts as one); `first_difference` gets the first index.
int CountEstimateDifferences(const std::vector<LogRow>& a, const std::vector<LogRow>& b,
                             size_t* first_difference = nullptr);

}  // namespace tacsim::metrics
