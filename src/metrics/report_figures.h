#pragma once
// Data tables behind the report's figures (paper Figs. 6-10), as CSV text for the plotting
// scripts in scripts/plot_*.py. All numbers come from the metrics code, the scripts only draw.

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

/// Fig 7: each run re-parametrised by true arc length, stations every `station_m` (linear
/// interpolation between samples, same instant for truth and estimate):
/// group,run,station_m,true_x_m,true_z_m,est_x_m,est_z_m
std::string Fig7StationsCsv(const std::vector<FigureRun>& runs, double station_m = 0.1);

/// Fig 8: body error e_B = p_SB,est - p_SB,true per row of the contact phase against the true
/// distance travelled: run,s_m,ex_m,ey_m,ez_m
std::string Fig8BodyErrorCsv(const std::vector<FigureRun>& runs);

/// Fig 9: one run's yaw of the UAV gamma_WB and of the wall gamma_WS (mocap, unwrapped, the wall
/// shifted by whole turns next to the UAV) and the revolute joint theta, from `before_s` before
/// t_c to the end of the log: t_s,yaw_WB_deg,yaw_WS_deg,theta_deg
std::string Fig9YawCsv(const std::vector<LogRow>& rows, const PhaseTimes& phase,
                       double before_s = 5.0);

/// Fig 10: top view of the body in W over the contact phase, true (mocap) and estimated
/// (p_SB,est mapped to W through the true wall frame): t_s,true_x_m,true_y_m,est_x_m,est_y_m
std::string Fig10TopViewCsv(const PhaseSamples& samples);

/// Issue 19: the wall-plane path of each run over the rows that fly it (FOLLOW): the true TCP in
/// the true S, the odometry's p_SO and the commanded p_SO_des, with the feedback the controller
/// flew on: run,feedback,true_x_m,true_z_m,est_x_m,est_z_m,des_x_m,des_z_m
std::string FeedbackPathsCsv(const std::vector<FigureRun>& runs);

}  // namespace tacsim::metrics
