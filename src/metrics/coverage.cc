#include "metrics/coverage.h"

namespace tacsim::metrics {

double CoveragePct(const std::vector<CoverageSample>& samples, const CoverageParams& params) {
  double covered = 0.0, total = 0.0;
  double window_true = 0.0, window_odom = 0.0;
  bool functional = true;
  for (size_t i = 1; i < samples.size(); ++i) {
    const CoverageSample& sample = samples[i];
    window_true += (sample.p_true - samples[i - 1].p_true).norm();
    window_odom += (sample.p_est - samples[i - 1].p_est).norm();
    functional = functional && sample.d_m < -params.min_compression_m && sample.est_valid;
    // a window closes at its length or with the last sample (the partial window counts too)
    if (window_true >= params.window_m || i + 1 == samples.size()) {
      total += window_true;
      if (functional && window_odom >= params.min_ratio * window_true) covered += window_true;
      window_true = window_odom = 0.0;
      functional = true;
    }
  }
  return total > 0.0 ? 100.0 * (covered / total) : 0.0;
}

std::vector<bool> FunctionalIncrements(const std::vector<CoverageSample>& samples,
                                       const CoverageParams& params) {
  std::vector<bool> functional_at(samples.size(), false);
  double window_true = 0.0, window_odom = 0.0;
  bool functional = true;
  size_t window_begin = 1;
  for (size_t i = 1; i < samples.size(); ++i) {
    const CoverageSample& sample = samples[i];
    window_true += (sample.p_true - samples[i - 1].p_true).norm();
    window_odom += (sample.p_est - samples[i - 1].p_est).norm();
    functional = functional && sample.d_m < -params.min_compression_m && sample.est_valid;
    // the same windows as CoveragePct
    if (window_true >= params.window_m || i + 1 == samples.size()) {
      const bool covered = functional && window_odom >= params.min_ratio * window_true;
      for (size_t k = window_begin; k <= i; ++k) functional_at[k] = covered;
      window_true = window_odom = 0.0;
      functional = true;
      window_begin = i + 1;
    }
  }
  return functional_at;
}

}  // namespace tacsim::metrics
