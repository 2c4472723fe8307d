#pragma once
// TUM trajectory files (t x y z qx qy qz qw, for evo) of the TCP and the body in S over the
// scored phase [t_c, end of the path), true and estimated (docs/run-folder.md); the TCP
// tracks also from t_c to the end of the run (departure and landing) under *_to_end.tum.

#include <string>
#include <vector>

#include "core/kinematics.h"
#include "metrics/contact_phase.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

enum class TumTrack {
  kTcpTrue,
  kTcpEstimate,
  kBodyTrue,
  kBodyEstimate,
  kTcpTrueToEnd,      ///< the TCP from t_c to the end of the log, true
  kTcpEstimateToEnd,  ///< and estimated (it stands still after the path)
};

/// Every track, in the order the run folder writes them.
constexpr TumTrack kTumTracks[] = {TumTrack::kTcpTrue,      TumTrack::kTcpEstimate,
                                   TumTrack::kBodyTrue,     TumTrack::kBodyEstimate,
                                   TumTrack::kTcpTrueToEnd, TumTrack::kTcpEstimateToEnd};

/// The file text for the rows of [phase.t_contact_us, phase.t_end_us) (t_end_us < 0: to the end
/// of the log; the *ToEnd tracks always run to the end). The TCP tracks carry the identity
/// orientation; the body tracks gamma_SB about z. Empty without contact.
std::string TumText(const std::vector<LogRow>& rows, const PhaseTimes& phase,
                    const EeGeometry& geometry, TumTrack track);

/// File names: tcp_true.tum, tcp_est.tum, body_true.tum, body_est.tum, tcp_true_to_end.tum,
/// tcp_est_to_end.tum.
const char* TumFileName(TumTrack track);

}  // namespace tacsim::metrics
