#include "metrics/tum.h"

#include <Eigen/Geometry>
#include <sstream>

#include "metrics/contact_truth.h"

namespace tacsim::metrics {

std::string TumText(const std::vector<LogRow>& rows, const PhaseTimes& phase,
                    const EeGeometry& geometry, TumTrack track) {
  const std::vector<WallFrameTruth> truth = WallFrameTruthFrom(rows, phase.t_contact_us, geometry);
  const size_t first = FirstRowAt(rows, phase.t_contact_us);
  const bool body = track == TumTrack::kBodyTrue || track == TumTrack::kBodyEstimate;
  const bool estimate = track == TumTrack::kTcpEstimate || track == TumTrack::kBodyEstimate ||
                        track == TumTrack::kTcpEstimateToEnd;
  const bool to_end = track == TumTrack::kTcpTrueToEnd || track == TumTrack::kTcpEstimateToEnd;
  // the scored phase ends with the path: evo-style tools compare exactly what metrics.json scores
  const int64_t t_end_us = to_end ? -1 : phase.t_end_us;
  std::ostringstream out;
  out.precision(9);
  for (size_t i = 0; i < truth.size(); ++i) {
    const LogRow& row = rows[first + i];
    if (t_end_us >= 0 && row.t_us >= t_end_us) break;
    Eigen::Vector3d p;
    double yaw;
    if (estimate) {
      p = body ? row.p_SB_est : row.p_SO_est;
      yaw = row.gamma_SB_est_rad;
    } else {
      p = body ? truth[i].p_SB : truth[i].p_SO;
      yaw = truth[i].gamma_SB_rad;
    }
    if (!body) yaw = 0.0;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    out << std::fixed << 1e-6 * static_cast<double>(row.t_us) << ' ' << p.x() << ' ' << p.y() << ' '
        << p.z() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  return out.str();
}

}  // namespace tacsim::metrics
