#pragma once
// Data tables behind the report's figures (paper Figs. 6-10), as CSV text for the plotting
// scripts in scripts/plot_*.py. All numbers come from the metrics code, the scripts only draw.

#include <cstdint>
#include <string>
#include <vector>

#include "metrics/contact_phase.h"
#include "metrics/phase_samples.h"
#include "metrics/report.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

/// A scored run as the figures need it.
struct FigureRun {
  std::string label;  ///< run folder name
  std::string group;  ///< Fig 7 group: the trajectory type (line, sine, ...)
  PhaseSamples samples;
};

/// Fig 6: every segment, as flown and calibrated:
/// variant,scenario,run,length_m,on_track_m,off_track_m,on_track_pct,off_track_pct,angle_defined
std::string Fig6SegmentsCsv(const std::vector<ReportRun>& runs);

/// Arc length of the commanded path point p_SO_des (x, z) over the contact phase's rows, the
/// nominal path parameter; the true distance travelled when the log has no commanded path.
std::vector<double> NominalArcLength(const PhaseSamples& samples);

/// Fig 7: each run re-parametrised by the nominal (commanded) arc length, stations every
/// `station_m` along the nominal path (and one at its end), so the same station is the same point
/// of the path in every run (linear interpolation between samples, same instant for truth and
/// estimate), with the true distance travelled and the commanded point there:
/// group,run,station_m,true_x_m,true_z_m,est_x_m,est_z_m,true_s_m,des_x_m,des_z_m
std::string Fig7StationsCsv(const std::vector<FigureRun>& runs, double station_m = 0.1);

/// Figs 7 and 8: one row per run with its path lengths over the contact phase (true, nominal,
/// estimated) and the fraction of its rows in contact, for the scripts to set apart the runs
/// whose contact phase failed: group,run,path_true_m,path_nominal_m,path_est_m,contact_fraction
std::string FigureRunsCsv(const std::vector<FigureRun>& runs);

/// Fig 8: body error e_B = p_SB,est - p_SB,true per row of the contact phase against the true
/// distance travelled and the nominal arc length: run,s_m,ex_m,ey_m,ez_m,s_nominal_m
std::string Fig8BodyErrorCsv(const std::vector<FigureRun>& runs);

/// Fig 9: which rows hold a failed rotary read. A failed read returns raw 0, i.e. theta =
/// -zero * resolution (about +14.6 deg with the default zero offset); a row is marked when one
/// of the encoder_read_failure faults (`fault_mask`, LogRow::fault_flags bits) is active and
/// theta is within `tolerance_rad` of that angle.
struct EncoderFailureMark {
  uint32_t fault_mask = 0;
  double theta_rad = 0.0;
  double tolerance_rad = 0.0;
  bool IsFailedRead(const LogRow& row) const;
};

/// Fig 9: one run's yaw of the UAV gamma_WB and of the wall gamma_WS (mocap, unwrapped, the wall
/// shifted by whole turns next to the UAV) and the revolute joint theta, from `before_s` before
/// t_c to the end of the log, and whether theta is a failed read (`failure`):
/// t_s,yaw_WB_deg,yaw_WS_deg,theta_deg,encoder_read_failed
std::string Fig9YawCsv(const std::vector<LogRow>& rows, const PhaseTimes& phase,
                       double before_s = 5.0, const EncoderFailureMark& failure = {});

/// Fig 10: top view of the body in W over the contact phase, true (mocap) and estimated
/// (p_SB,est mapped to W through the true wall frame): t_s,true_x_m,true_y_m,est_x_m,est_y_m
std::string Fig10TopViewCsv(const PhaseSamples& samples);

/// The wall-plane path of each run over the rows that fly it (FOLLOW): the true TCP in
/// the true S, the odometry's p_SO and the commanded p_SO_des, with the feedback the controller
/// flew on: run,feedback,true_x_m,true_z_m,est_x_m,est_z_m,des_x_m,des_z_m
std::string FeedbackPathsCsv(const std::vector<FigureRun>& runs);

}  // namespace tacsim::metrics
