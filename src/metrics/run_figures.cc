#include "metrics/run_figures.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "metrics/figure_text.h"
#include "metrics/slip_scoring.h"

namespace tacsim::metrics {
namespace {

double Seconds(int64_t t_us) { return 1e-6 * static_cast<double>(t_us); }

// the row's TCP error over the contact phase (empty outside it); `next` walks the phase rows
// alongside the log rows, both in time order
std::string TcpError(const LogRow& row, const PhaseSamples& phase, size_t* next) {
  while (*next < phase.size() && phase.rows[*next].t_us < row.t_us) ++*next;
  if (*next >= phase.size() || phase.rows[*next].t_us != row.t_us) return "";
  return FigureNum((phase.p_est_xz[*next] - phase.p_true_xz[*next]).norm());
}

}  // namespace

std::string RunTimelineCsv(const std::vector<LogRow>& rows, const PhaseSamples& phase,
                           const EncoderFailureMark& failure) {
  std::ostringstream o;
  o << "t_s,mission_state,in_contact,yaw_WB_deg,yaw_WS_deg,theta_deg,encoder_read_failed,"
       "compression_mm,slip_x19_mps,slip_x13_mps,true_slip,est_slip,fault_flags,tcp_error_m\n";
  MocapYaws yaws;
  size_t next = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const LogRow& row = rows[i];
    const MocapYaws::Yaws yaw = yaws.Next(row);
    const double dt = i == 0 ? 0.0 : Seconds(row.t_us - rows[i - 1].t_us);
    double slip_mps[2] = {0.0, 0.0};
    for (int ball = 0; ball < 2; ++ball) {
      if (dt > 0.0) slip_mps[ball] = row.true_slip_m[ball] / dt;
    }
    const bool true_slip = std::max(slip_mps[0], slip_mps[1]) > kSlipTruthSpeedMps;
    CsvLine(o, Seconds(row.t_us), row.mission_state, row.in_contact, yaw.body_deg, yaw.wall_deg,
            row.joint_theta_rad * kRadToDeg, failure.IsFailedRead(row), -1e3 * row.joint_d_m,
            slip_mps[0], slip_mps[1], true_slip, row.est_slip, row.fault_flags,
            TcpError(row, phase, &next));
  }
  return o.str();
}

std::string RunWallPathCsv(const PhaseSamples& phase) {
  std::ostringstream o;
  o << "t_s,true_x_m,true_z_m,est_x_m,est_z_m,des_x_m,des_z_m,in_contact\n";
  for (size_t i = 0; i < phase.size(); ++i) {
    const LogRow& row = phase.rows[i];
    CsvLine(o, Seconds(row.t_us), phase.p_true_xz[i].x(), phase.p_true_xz[i].y(),
            phase.p_est_xz[i].x(), phase.p_est_xz[i].y(), row.p_SO_des.x(), row.p_SO_des.z(),
            row.in_contact);
  }
  return o.str();
}

std::string RunSegmentsCsv(const PhaseSamples& phase, const std::vector<SegmentError>& segments) {
  std::ostringstream o;
  o << "length_m,t_begin_s,t_end_s,on_track_pct,off_track_pct,angle_defined,functional\n";
  for (const SegmentError& e : segments) {
    if (e.end >= phase.size()) continue;  // cut on other samples: no times to give it
    CsvLine(o, e.nominal_length_m, Seconds(phase.rows[e.begin].t_us),
            Seconds(phase.rows[e.end].t_us), e.on_track_pct(), e.off_track_pct(), e.angle_defined,
            e.functional);
  }
  return o.str();
}

}  // namespace tacsim::metrics
