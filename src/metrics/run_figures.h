#pragma once
// Data tables behind the per-run figures (scripts/plot_run.py): one run's whole flight on a time
// axis, its wall-plane path and its track errors per segment. As for the report's figures
// (report_figures.h) the numbers come from the metrics code; the script only draws.

#include <string>
#include <vector>

#include "metrics/phase_samples.h"
#include "metrics/report_figures.h"
#include "metrics/run_log.h"
#include "metrics/track_errors.h"

namespace tacsim::metrics {

/// Every log row of the flight: the mission state, contact, the yaws of Fig. 9 (the UAV's and the
/// wall's, from motion capture, unwrapped), the revolute joint theta and whether it is a failed
/// read (`failure`), the spring compression, each ball's true slip speed (slip distance since the
/// previous row over the row interval) and `true_slip` (either above kSlipTruthSpeedMps, the
/// truth of the slip scoring), the estimator's slip flag, the active fault bits and, over the
/// contact phase (`phase`), the wall-plane TCP error |p_SO,est - p_SO,true| (empty elsewhere):
/// t_s,mission_state,in_contact,yaw_WB_deg,yaw_WS_deg,theta_deg,encoder_read_failed,
/// compression_mm,slip_x19_mps,slip_x13_mps,true_slip,est_slip,fault_flags,tcp_error_m
std::string RunTimelineCsv(const std::vector<LogRow>& rows, const PhaseSamples& phase,
                           const EncoderFailureMark& failure = {});

/// The contact phase's wall-plane TCP path: true (in the true S), estimated and commanded:
/// t_s,true_x_m,true_z_m,est_x_m,est_z_m,des_x_m,des_z_m,in_contact
std::string RunWallPathCsv(const PhaseSamples& phase);

/// One row per segment (paper eqs 18-20) of `segments`, cut on `phase`, with its time span:
/// length_m,t_begin_s,t_end_s,on_track_pct,off_track_pct,angle_defined,functional
std::string RunSegmentsCsv(const PhaseSamples& phase, const std::vector<SegmentError>& segments);

}  // namespace tacsim::metrics
