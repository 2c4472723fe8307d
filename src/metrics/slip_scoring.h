#pragma once
// Scores the dual-ball slip flag (log.csv est_slip) against the simulation's contact truth
// (true_slip_x19_m / true_slip_x13_m: each ball's contact-point slip distance over the row's
// trackball window).

#include <cstdint>
#include <vector>

#include "metrics/contact_phase.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

/// Default truth threshold: a sample truly slips when a ball's mean contact-point slip speed over
/// the trackball window exceeds this (0.75 mm of slide per 50 ms sample, ~5 X19 counts: the size
/// the detector's tolerance can resolve at the paper's 0.1 m/s).
constexpr double kSlipTruthSpeedMps = 0.015;

struct SlipDetectionScore {
  double truth_speed_mps = kSlipTruthSpeedMps;  ///< threshold on the true slip speed [m/s]
  int samples = 0;         ///< scored rows: valid estimate within the contact phase
  int true_positive = 0;   ///< flagged and truly slipping
  int false_positive = 0;  ///< flagged, no true slip
  int false_negative = 0;  ///< true slip, not flagged
  int ball_correct = 0;    ///< true positives whose suspected ball slipped the most
  /// TP / (TP + FP); negative when nothing was flagged (undefined)
  double precision = -1.0;
  /// TP / (TP + FN); negative when nothing truly slipped (undefined)
  double recall = -1.0;
  double flagged_per_100 = 0.0;  ///< flagged rows per 100 scored rows
};

/// Adds precision, recall and flagged_per_100 from the counts.
void FinishSlipScore(SlipDetectionScore* score);

/// Scores the rows with a valid estimate in [phase.t_contact_us, phase.t_end_us) (t_end < 0: to
/// the end); the first row of the log has no window and is skipped.
SlipDetectionScore ScoreSlipDetection(const std::vector<LogRow>& rows, const PhaseTimes& phase,
                                      double truth_speed_mps = kSlipTruthSpeedMps);

}  // namespace tacsim::metrics
