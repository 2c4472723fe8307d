#include "metrics/coverage.h"

#include "core/test_defect.h"

namespace tacsim::metrics {
namespace {

// Calls visit(first_increment, last_increment, window_true_m, covered) for each coverage window
// in order (CoverageParams: a window closes at its length or with the last sample).
template <typename Visit>
void ForEachWindow(const std::vector<CoverageSample>& samples, const CoverageParams& params,
                   Visit visit) {
  double window_true = 0.0, window_odom = 0.0;
  bool functional = true;
  size_t window_begin = 1;
  const double min_compression_m = core::TestDefectActive(core::TestDefect::kCoverageThreshold2p5mm)
                                       ? 0.0025
                                       : params.min_compression_m;
  for (size_t i = 1; i < samples.size(); ++i) {
    const CoverageSample& sample = samples[i];
    window_true += (sample.p_true - samples[i - 1].p_true).norm();
    window_odom += (sample.p_est - samples[i - 1].p_est).norm();
    functional = functional && sample.d_m < -min_compression_m && sample.est_valid;
    // the partial window at the end counts too
    if (window_true >= params.window_m || i + 1 == samples.size()) {
      visit(window_begin, i, window_true,
            functional && window_odom >= params.min_ratio * window_true);
      window_true = window_odom = 0.0;
      functional = true;
      window_begin = i + 1;
    }
  }
}

}  // namespace

double CoveragePct(const std::vector<CoverageSample>& samples, const CoverageParams& params) {
  double covered = 0.0, total = 0.0;
  ForEachWindow(samples, params, [&](size_t, size_t, double window_true_m, bool is_covered) {
    total += window_true_m;
    if (is_covered) covered += window_true_m;
  });
  return total > 0.0 ? 100.0 * (covered / total) : 0.0;
}

std::vector<bool> FunctionalIncrements(const std::vector<CoverageSample>& samples,
                                       const CoverageParams& params) {
  std::vector<bool> functional_at(samples.size(), false);
  ForEachWindow(samples, params, [&](size_t first, size_t last, double, bool is_covered) {
    for (size_t k = first; k <= last; ++k) functional_at[k] = is_covered;
  });
  return functional_at;
}

}  // namespace tacsim::metrics
