#include "metrics/run_metrics.h"

#include <cmath>

#include "core/rotation.h"

namespace tacsim::metrics {

std::vector<SegmentError> AllSegmentErrors(const PhaseSamples& samples,
                                           const std::vector<double>& lengths_m,
                                           const CoverageParams& coverage) {
  std::vector<SegmentError> all;
  for (double length_m : lengths_m) {
    const std::vector<SegmentError> segments =
        SegmentErrors(samples.p_true_xz, samples.p_est_xz, length_m);
    all.insert(all.end(), segments.begin(), segments.end());
  }
  MarkFunctional(FunctionalIncrements(CoverageSamples(samples), coverage), &all);
  return all;
}

void MarkFunctional(const std::vector<bool>& functional_increments,
                    std::vector<SegmentError>* segments) {
  for (SegmentError& e : *segments) {
    e.functional = true;
    for (size_t k = e.begin + 1; k <= e.end && e.functional; ++k) {
      e.functional = k < functional_increments.size() && functional_increments[k];
    }
  }
}

std::vector<SegmentError> FunctionalOnly(const std::vector<SegmentError>& segments) {
  std::vector<SegmentError> out;
  for (const SegmentError& e : segments) {
    if (e.functional) out.push_back(e);
  }
  return out;
}

std::vector<TrackErrorSummary> SummarizeTrackErrors(const std::vector<SegmentError>& segments,
                                                    const std::vector<double>& lengths_m) {
  std::vector<TrackErrorSummary> summaries;
  for (double length_m : lengths_m) {
    std::vector<double> on, off;
    for (const SegmentError& e : segments) {
      if (e.nominal_length_m != length_m) continue;
      on.push_back(e.on_track_pct());
      if (e.angle_defined) off.push_back(e.off_track_pct());
    }
    TrackErrorSummary s;
    s.length_m = length_m;
    s.segments = static_cast<int>(on.size());
    s.on_track_pct = ComputeBoxStats(on);
    s.off_track_pct = ComputeBoxStats(off);
    summaries.push_back(s);
  }
  return summaries;
}

std::vector<CoverageSample> CoverageSamples(const PhaseSamples& samples) {
  std::vector<CoverageSample> coverage(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    coverage[i].p_true = samples.p_true_xz[i];
    coverage[i].p_est = samples.p_est_xz[i];
    coverage[i].d_m = samples.rows[i].joint_d_m;
    coverage[i].est_valid = samples.rows[i].est_valid;
  }
  return coverage;
}

RunMetrics ComputeRunMetrics(const std::vector<LogRow>& rows, const PhaseTimes& phase,
                             const EeGeometry& geometry, const MetricsConfig& config) {
  RunMetrics m;
  m.t_contact_s = phase.t_contact_us >= 0 ? 1e-6 * phase.t_contact_us : -1.0;
  m.t_aligned_s = phase.t_aligned_us >= 0 ? 1e-6 * phase.t_aligned_us : -1.0;
  m.coverage_params = config.coverage;
  const PhaseSamples samples = ExtractPhase(rows, phase, geometry, config.truth);
  if (samples.empty()) {
    m.track_errors = SummarizeTrackErrors({}, config.segment_lengths_m);
    for (double ratio : config.coverage_sensitivity_ratios)
      m.coverage_sensitivity.push_back({ratio, 0.0});
    return m;
  }
  const size_t n = samples.size();
  m.contact_rows = static_cast<int>(n);

  std::vector<double> yaw_errors_deg;
  yaw_errors_deg.reserve(n);
  Eigen::Vector3d body_error_sum = Eigen::Vector3d::Zero();
  double body_error_squares = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const LogRow& row = samples.rows[i];
    if (i > 0) {
      m.path_length_odom_m += (samples.p_est_xz[i] - samples.p_est_xz[i - 1]).norm();
    }
    if (row.in_contact) {
      yaw_errors_deg.push_back(WrapAngle(row.gamma_SB_est_rad - samples.truth[i].gamma_SB_rad) *
                               kRadToDeg);
    }
    // Fig 8: e_B = p_SB,est - R_S^T (p_WB,true - p_WO,true(t_c))
    const Eigen::Vector3d body_error = row.p_SB_est - samples.truth[i].p_SB;
    body_error_sum += body_error;
    body_error_squares += body_error.squaredNorm();
  }
  m.path_length_true_m = samples.s_true_m.back();
  m.yaw_error_deg = ComputeStats(yaw_errors_deg);
  const Eigen::Vector3d body_error_mean = body_error_sum / static_cast<double>(n);
  m.body_error_x_mean_m = body_error_mean.x();
  m.body_error_y_mean_m = body_error_mean.y();
  m.body_error_z_mean_m = body_error_mean.z();
  m.body_error_rms_m = std::sqrt(body_error_squares / static_cast<double>(n));
  for (size_t i = n; i-- > 0;) {
    if (samples.rows[i].in_contact) {
      m.tcp_error_final_m = (samples.p_est_xz[i] - samples.p_true_xz[i]).norm();
      break;
    }
  }

  const std::vector<CoverageSample> coverage = CoverageSamples(samples);
  m.coverage_pct = CoveragePct(coverage, config.coverage);
  for (double ratio : config.coverage_sensitivity_ratios) {
    CoverageParams params = config.coverage;
    params.min_ratio = ratio;
    m.coverage_sensitivity.push_back({ratio, CoveragePct(coverage, params)});
  }

  m.segments = AllSegmentErrors(samples, config.segment_lengths_m, config.coverage);
  m.track_errors = SummarizeTrackErrors(m.segments, config.segment_lengths_m);
  m.feedback = ScoreFeedback(samples);
  return m;
}

}  // namespace tacsim::metrics
