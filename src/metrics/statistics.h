#pragma once
// Descriptive statistics used by every metric: mean/min/max/std and the box-plot summary
// (percentiles by linear interpolation between closest ranks, numpy's default "linear" method,
// and Tukey outliers beyond 1.5 IQR, matplotlib's default whiskers).

#include <vector>

namespace tacsim::metrics {

struct Stats {
  double mean = 0.0, min = 0.0, max = 0.0;
  double std = 0.0;  ///< sample standard deviation (n - 1); 0 for fewer than two values
  int count = 0;
};

/// Mean, extremes and sample std; all zero (count 0) for an empty list.
Stats ComputeStats(const std::vector<double>& values);

/// The p-th percentile (p in [0, 100]) of `values` by linear interpolation between closest ranks:
/// rank h = (n - 1) p / 100, value = v[floor h] + (h - floor h) (v[floor h + 1] - v[floor h]) on
/// the sorted values. NaN for an empty list.
double Percentile(std::vector<double> values, double p);

/// Box-plot summary of one sample.
struct BoxStats {
  int count = 0;
  double p10 = 0.0, p25 = 0.0, p50 = 0.0, p75 = 0.0, p90 = 0.0;
  double mean = 0.0;
  /// values outside [p25 - 1.5 IQR, p75 + 1.5 IQR], IQR = p75 - p25
  int outliers = 0;
  int outliers_low = 0;   ///< of which below
  int outliers_high = 0;  ///< of which above
};

/// BoxStats of `values` (count 0 and all zero when empty).
BoxStats ComputeBoxStats(const std::vector<double>& values);

}  // namespace tacsim::metrics
