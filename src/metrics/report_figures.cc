#include "metrics/report_figures.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/rotation.h"
#include "metrics/figure_text.h"

namespace tacsim::metrics {
bool EncoderFailureMark::IsFailedRead(const LogRow& row) const {
  if ((row.fault_flags & fault_mask) == 0) return false;
  return std::abs(WrapAngle(row.joint_theta_rad - theta_rad)) <= tolerance_rad;
}

std::string Fig6SegmentsCsv(const std::vector<ReportRun>& runs) {
  std::ostringstream o;
  o << "variant,scenario,run,length_m,on_track_m,off_track_m,on_track_pct,off_track_pct,"
       "angle_defined,functional\n";
  const char* names[] = {"raw", "calibrated", "calibrated_functional"};
  for (const ReportRun& run : runs) {
    if (!run.scored) continue;
    const std::vector<SegmentError>* lists[] = {&run.segments_raw, &run.segments_calibrated,
                                                &run.segments_calibrated_functional};
    for (int variant = 0; variant < 3; ++variant) {
      for (const SegmentError& e : *lists[variant]) {
        CsvLine(o, names[variant], run.name, run.dir, e.nominal_length_m, e.on_track_m,
                e.off_track_m, e.on_track_pct(), e.off_track_pct(), e.angle_defined, e.functional);
      }
    }
  }
  return o.str();
}

std::vector<double> NominalArcLength(const PhaseSamples& p) {
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) {
    const Eigen::Vector3d d = p.rows[i].p_SO_des - p.rows[i - 1].p_SO_des;
    s[i] = s[i - 1] + std::hypot(d.x(), d.z());
  }
  // a log without the commanded path (an external log): the true distance travelled instead
  if (s.empty() || s.back() < 1e-6) return p.s_true_m;
  return s;
}

std::string Fig7StationsCsv(const std::vector<FigureRun>& runs, double station_m) {
  std::ostringstream o;
  o << "group,run,station_m,true_x_m,true_z_m,est_x_m,est_z_m,true_s_m,des_x_m,des_z_m\n";
  for (const FigureRun& run : runs) {
    const PhaseSamples& p = run.samples;
    if (p.size() < 2) continue;
    const std::vector<double> nominal = NominalArcLength(p);
    // stations every station_m, and the path's end when the last one falls short of it
    std::vector<double> stations;
    for (int k = 0; k * station_m <= nominal.back() + 1e-9; ++k) stations.push_back(k * station_m);
    if (nominal.back() - stations.back() > 1e-3 * station_m) stations.push_back(nominal.back());
    size_t i = 0;
    for (const double s : stations) {
      // the first sample pair whose nominal arc length reaches s
      while (i + 1 < p.size() && nominal[i + 1] < s) ++i;
      const size_t j = std::min(i + 1, p.size() - 1);
      const double ds = nominal[j] - nominal[i];
      const double a = ds > 0.0 ? std::clamp((s - nominal[i]) / ds, 0.0, 1.0) : 0.0;
      const Eigen::Vector2d t = p.p_true_xz[i] + a * (p.p_true_xz[j] - p.p_true_xz[i]);
      const Eigen::Vector2d e = p.p_est_xz[i] + a * (p.p_est_xz[j] - p.p_est_xz[i]);
      const Eigen::Vector3d d = p.rows[i].p_SO_des + a * (p.rows[j].p_SO_des - p.rows[i].p_SO_des);
      const double true_s = p.s_true_m[i] + a * (p.s_true_m[j] - p.s_true_m[i]);
      CsvLine(o, run.group, run.label, s, t.x(), t.y(), e.x(), e.y(), true_s, d.x(), d.z());
    }
  }
  return o.str();
}

std::string FigureRunsCsv(const std::vector<FigureRun>& runs) {
  std::ostringstream o;
  o << "group,run,path_true_m,path_nominal_m,path_est_m,contact_fraction\n";
  for (const FigureRun& run : runs) {
    const PhaseSamples& p = run.samples;
    if (p.empty()) continue;
    const std::vector<double> nominal = NominalArcLength(p);
    double est = 0.0;
    size_t in_contact = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      if (i > 0) est += (p.p_est_xz[i] - p.p_est_xz[i - 1]).norm();
      in_contact += p.rows[i].in_contact ? 1 : 0;
    }
    CsvLine(o, run.group, run.label, p.s_true_m.back(), nominal.back(), est,
            static_cast<double>(in_contact) / static_cast<double>(p.size()));
  }
  return o.str();
}

std::string FeedbackPathsCsv(const std::vector<FigureRun>& runs) {
  std::ostringstream o;
  o << "run,feedback,true_x_m,true_z_m,est_x_m,est_z_m,des_x_m,des_z_m\n";
  for (const FigureRun& run : runs) {
    const PhaseSamples& p = run.samples;
    bool tactile = false;
    for (const LogRow& row : p.rows) tactile = tactile || row.feedback_tactile;
    for (size_t i = 0; i < p.size(); ++i) {
      const LogRow& row = p.rows[i];
      if (!row.trajectory_active) continue;
      CsvLine(o, run.label, tactile ? "tactile" : "mocap", p.p_true_xz[i].x(), p.p_true_xz[i].y(),
              p.p_est_xz[i].x(), p.p_est_xz[i].y(), row.p_SO_des.x(), row.p_SO_des.z());
    }
  }
  return o.str();
}

std::string Fig8BodyErrorCsv(const std::vector<FigureRun>& runs) {
  std::ostringstream o;
  o << "run,s_m,ex_m,ey_m,ez_m,s_nominal_m\n";
  for (const FigureRun& run : runs) {
    const PhaseSamples& p = run.samples;
    const std::vector<double> nominal = NominalArcLength(p);
    for (size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector3d e = p.rows[i].p_SB_est - p.truth[i].p_SB;
      CsvLine(o, run.label, p.s_true_m[i], e.x(), e.y(), e.z(), nominal[i]);
    }
  }
  return o.str();
}

std::string Fig9YawCsv(const std::vector<LogRow>& rows, const PhaseTimes& phase, double before_s,
                       const EncoderFailureMark& failure) {
  std::ostringstream o;
  o << "t_s,yaw_WB_deg,yaw_WS_deg,theta_deg,encoder_read_failed\n";
  const int64_t from_us =
      phase.t_contact_us < 0 ? 0 : phase.t_contact_us - std::llround(before_s * 1e6);
  MocapYaws yaws;
  for (const LogRow& row : rows) {
    if (row.t_us < from_us) continue;
    const MocapYaws::Yaws yaw = yaws.Next(row);
    CsvLine(o, 1e-6 * static_cast<double>(row.t_us), yaw.body_deg, yaw.wall_deg,
            row.joint_theta_rad * kRadToDeg, failure.IsFailedRead(row));
  }
  return o.str();
}

std::string Fig10TopViewCsv(const PhaseSamples& samples) {
  std::ostringstream o;
  o << "t_s,true_x_m,true_y_m,est_x_m,est_y_m\n";
  for (size_t i = 0; i < samples.size(); ++i) {
    const LogRow& row = samples.rows[i];
    const Eigen::Vector3d p_WB_est = samples.frame.p_WS + samples.frame.R_WS * row.p_SB_est;
    CsvLine(o, 1e-6 * static_cast<double>(row.t_us), row.mocap_p_WB.x(), row.mocap_p_WB.y(),
            p_WB_est.x(), p_WB_est.y());
  }
  return o.str();
}

}  // namespace tacsim::metrics
