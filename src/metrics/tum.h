#pragma once
// TUM trajectory files (t x y z qx qy qz qw, for evo) of the TCP and the body in S over the
// contact phase, true and estimated (design.md "Run folder").

#include <string>
#include <vector>

#include "core/kinematics.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

enum class TumTrack { kTcpTrue, kTcpEstimate, kBodyTrue, kBodyEstimate };

/// The file text for the rows from the first at or after t_contact_us to the end of the log (the
/// TCP tracks carry the identity orientation; the body tracks gamma_SB about z). Empty without
/// contact.
std::string TumText(const std::vector<LogRow>& rows, int64_t t_contact_us,
                    const EeGeometry& geometry, TumTrack track);

/// File names of the four tracks: tcp_true.tum, tcp_est.tum, body_true.tum, body_est.tum.
const char* TumFileName(TumTrack track);

}  // namespace tacsim::metrics
