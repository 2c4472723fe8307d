#pragma once
// TUM trajectory files (t x y z qx qy qz qw, for evo) of the TCP and the body in S over the
// scored phase [t_c, end of the path), true and estimated (docs/run-folder.md); the TCP
// tracks also from t_c to the end of the run (departure and landing) under *_to_end.tum.

#include <array>
#include <string>
#include <vector>

#include "core/kinematics.h"
#include "core/named_values.h"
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

/// Every track with its file name, in the order the run folder writes them.
inline constexpr std::array<NamedValue<TumTrack>, 6> kTumTracks = {{
    {TumTrack::kTcpTrue, "tcp_true.tum", ""},
    {TumTrack::kTcpEstimate, "tcp_est.tum", ""},
    {TumTrack::kBodyTrue, "body_true.tum", ""},
    {TumTrack::kBodyEstimate, "body_est.tum", ""},
    {TumTrack::kTcpTrueToEnd, "tcp_true_to_end.tum", ""},
    {TumTrack::kTcpEstimateToEnd, "tcp_est_to_end.tum", ""},
}};
static_assert(RowsAreIndexed(kTumTracks), "kTumTracks: one row per TumTrack");

/// The file text for the rows of [phase.t_contact_us, phase.t_end_us) (t_end_us < 0: to the end
/// of the log; the *ToEnd tracks always run to the end). The TCP tracks carry the identity
/// orientation; the body tracks gamma_SB about z. Empty without contact.
std::string TumText(const std::vector<LogRow>& rows, const PhaseTimes& phase,
                    const EeGeometry& geometry, TumTrack track);

/// The track's file name (kTumTracks).
inline const char* TumFileName(TumTrack track) { return NameOf(kTumTracks, track); }

}  // namespace tacsim::metrics
