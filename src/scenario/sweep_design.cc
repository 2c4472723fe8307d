#include "scenario/sweep_design.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/rng.h"

namespace tacsim {
namespace {

// a deterministic uniform stream on [0, 1): SplitMix64 of a counter, top 53 bits
class UnitStream {
 public:
  explicit UnitStream(uint64_t seed) : state_(SplitMix64(seed ^ 0x5eed5eedULL)) {}
  double Next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return static_cast<double>(SplitMix64(state_) >> 11) * 0x1.0p-53;
  }
  // 0 <= index < n
  size_t Index(size_t n) { return std::min(n - 1, static_cast<size_t>(Next() * n)); }

 private:
  uint64_t state_;
};

// u in [0, 1) onto the axis: linear, or geometric for a log range
double RangeValue(const SweepAxis& axis, double u) {
  if (axis.log)
    return std::exp(std::log(axis.from) + u * (std::log(axis.to) - std::log(axis.from)));
  return axis.from + u * (axis.to - axis.from);
}

// the axis' value at u in [0, 1): a stratum of the listed values, or a continuous sample
std::string ValueAt(const SweepAxis& axis, const std::vector<std::string>& listed, double u) {
  if (!listed.empty()) {
    return listed[std::min(listed.size() - 1, static_cast<size_t>(u * listed.size()))];
  }
  return SampleText(RangeValue(axis, u));
}

}  // namespace

std::vector<std::string> SweepPoint::Overrides(const std::vector<SweepAxis>& axes) const {
  std::vector<std::string> sets;
  for (size_t a = 0; a < axes.size() && a < values.size(); ++a) {
    sets.push_back(axes[a].key + "=" + values[a]);
  }
  return sets;
}

std::string SampleText(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

std::vector<std::string> AxisValues(const SweepAxis& axis) {
  if (!axis.is_range) return axis.values;
  std::vector<std::string> values;
  for (int i = 0; i < axis.steps; ++i) {
    const double u = axis.steps == 1 ? 0.0 : static_cast<double>(i) / (axis.steps - 1);
    // the ends exactly as given, the steps between in their shortest exact form
    const double value = i == 0 ? axis.from : i == axis.steps - 1 ? axis.to : RangeValue(axis, u);
    // 10 significant digits: 0.15, not the 0.15000000000000002 of the arithmetic; 4 between
    // the ends of a log range (0.3634, not 0.3634241186: the run gets the text as written)
    char text[32];
    const bool log_step = axis.log && i > 0 && i < axis.steps - 1;
    std::snprintf(text, sizeof(text), log_step ? "%.4g" : "%.10g", value);
    values.push_back(text);
  }
  return values;
}

std::vector<SweepPoint> ExpandSweep(const SweepSpec& spec) {
  std::vector<std::vector<std::string>> listed;
  for (const SweepAxis& axis : spec.axes) listed.push_back(AxisValues(axis));
  std::vector<SweepPoint> points;
  if (spec.design == SweepDesign::kGrid) {
    size_t total = 1;
    for (const auto& values : listed) total *= values.size();
    for (size_t i = 0; i < total; ++i) {
      SweepPoint point;
      point.index = static_cast<int>(i);
      size_t rest = i;
      point.values.resize(listed.size());
      // the last axis varies fastest
      for (size_t a = listed.size(); a-- > 0;) {
        point.values[a] = listed[a][rest % listed[a].size()];
        rest /= listed[a].size();
      }
      points.push_back(std::move(point));
    }
    return points;
  }
  const size_t n = static_cast<size_t>(spec.samples);
  UnitStream stream(spec.design_seed);
  // a Latin hypercube: per axis a random permutation of the n strata, a random spot in each
  std::vector<std::vector<size_t>> strata(spec.axes.size());
  if (spec.design == SweepDesign::kLatinHypercube) {
    for (auto& order : strata) {
      order.resize(n);
      std::iota(order.begin(), order.end(), size_t{0});
      for (size_t i = n; i-- > 1;) std::swap(order[i], order[stream.Index(i + 1)]);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    SweepPoint point;
    point.index = static_cast<int>(i);
    for (size_t a = 0; a < spec.axes.size(); ++a) {
      const double u = spec.design == SweepDesign::kLatinHypercube
                           ? (static_cast<double>(strata[a][i]) + stream.Next()) / n
                           : stream.Next();
      point.values.push_back(ValueAt(spec.axes[a], listed[a], u));
    }
    points.push_back(std::move(point));
  }
  return points;
}

}  // namespace tacsim
