#include "metrics/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tacsim::metrics {
namespace {

double SortedPercentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = (static_cast<double>(sorted.size()) - 1.0) * std::clamp(p, 0.0, 100.0) / 100.0;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

Stats ComputeStats(const std::vector<double>& values) {
  Stats s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  double sum = 0.0;
  s.min = values.front();
  s.max = values.front();
  for (double v : values) {
    sum += v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  s.mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  return s;
}

double Percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return SortedPercentile(values, p);
}

BoxStats ComputeBoxStats(const std::vector<double>& values) {
  BoxStats b;
  b.count = static_cast<int>(values.size());
  if (values.empty()) return b;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  b.p10 = SortedPercentile(sorted, 10.0);
  b.p25 = SortedPercentile(sorted, 25.0);
  b.p50 = SortedPercentile(sorted, 50.0);
  b.p75 = SortedPercentile(sorted, 75.0);
  b.p90 = SortedPercentile(sorted, 90.0);
  double sum = 0.0;
  for (double v : sorted) sum += v;
  b.mean = sum / static_cast<double>(sorted.size());
  const double iqr = b.p75 - b.p25;
  const double low = b.p25 - 1.5 * iqr;
  const double high = b.p75 + 1.5 * iqr;
  for (double v : sorted) {
    if (v < low) ++b.outliers_low;
    if (v > high) ++b.outliers_high;
  }
  b.outliers = b.outliers_low + b.outliers_high;
  return b;
}

}  // namespace tacsim::metrics
