#pragma once
// The rows of a run's contact phase [t_c, t_end) paired with their ground truth in S (eq 17):
// the common input of every per-run metric and of the report's figures.

#include <Eigen/Core>
#include <vector>

#include "core/kinematics.h"
#include "metrics/contact_phase.h"
#include "metrics/contact_truth.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

struct PhaseSamples {
  std::vector<LogRow> rows;                ///< the log rows of the contact phase
  std::vector<WallFrameTruth> truth;       ///< truth of the same rows
  TrueWallFrame frame;                     ///< the true S in W
  std::vector<Eigen::Vector2d> p_true_xz;  ///< true TCP in the wall plane (x, z) [m]
  std::vector<Eigen::Vector2d> p_est_xz;   ///< estimated TCP in the wall plane [m]
  std::vector<double> s_true_m;            ///< cumulative true wall-plane path length [m]

  size_t size() const { return rows.size(); }
  bool empty() const { return rows.empty(); }
};

/// Rows from the first at or after t_contact_us up to (excluding) the first at or after
/// t_end_us (t_end_us < 0: to the end of the log). Empty when there is no contact.
/// `source` picks the truth (contact_truth.h).
PhaseSamples ExtractPhase(const std::vector<LogRow>& rows, const PhaseTimes& phase,
                          const EeGeometry& geometry, TruthSource source = TruthSource::kMocap);

}  // namespace tacsim::metrics
