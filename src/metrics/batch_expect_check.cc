#include "metrics/batch_expect_check.h"

#include <algorithm>
#include <limits>

namespace tacsim::metrics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char kRunsScored[] = "runs_scored";
constexpr const char kPhysicalPrefix[] = "physical_truth.";
constexpr const char* kScalars[] = {"coverage_pct", "yaw_error_deg_mean", "yaw_error_deg_min",
                                    "yaw_error_deg_max", "yaw_error_deg_std"};
constexpr const char* kDistributions[] = {"on_track_pct", "off_track_pct"};

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// NAME[@LEN][.pXX] of an on/off-track distribution, by the per-run grammar
bool IsDistribution(const std::string& metric) {
  for (const char* d : kDistributions) {
    if (StartsWith(metric, d) && IsKnownExpectMetric(metric)) return true;
  }
  return false;
}

nlohmann::json Member(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) ? j[key] : nlohmann::json();
}

// the pooled statistics in metrics.json's layout, so the per-run evaluator reads them
nlohmann::json PooledView(const nlohmann::json& g) {
  const nlohmann::json on = Member(g, "on_track_pct");
  const nlohmann::json off = Member(g, "off_track_pct");
  nlohmann::json view = nlohmann::json::object();
  view["coverage_pct"] = Member(g, "coverage_pct_mean");
  view["yaw_error_deg"] = Member(g, "yaw_error_deg");
  view["on_track_pct"] = Member(on, "raw");
  view["off_track_pct"] = Member(off, "raw");
  view["physical_truth"] = {{"on_track_pct", Member(on, "raw_physical_truth")},
                            {"off_track_pct", Member(off, "raw_physical_truth")}};
  return view;
}

}  // namespace

bool IsKnownBatchExpectMetric(const std::string& metric) {
  if (metric == kRunsScored) return true;
  if (std::find(std::begin(kScalars), std::end(kScalars), metric) != std::end(kScalars)) {
    return true;
  }
  const std::string prefix = kPhysicalPrefix;
  return IsDistribution(StartsWith(metric, prefix) ? metric.substr(prefix.size()) : metric);
}

const std::vector<std::string>& BatchExpectMetricNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names(std::begin(kScalars), std::end(kScalars));
    names.push_back(kRunsScored);
    for (const char* d : kDistributions) names.push_back(d);
    for (const char* d : kDistributions) names.push_back(std::string(kPhysicalPrefix) + d);
    return names;
  }();
  return kNames;
}

std::vector<BandCheck> CheckBatchExpectBand(const std::string& metric, const ExpectBounds& bounds,
                                            const nlohmann::json& scenario_summary) {
  std::vector<BandCheck> out;
  if (!IsKnownBatchExpectMetric(metric)) {
    BandCheck unknown;
    unknown.metric = metric;
    unknown.value = kNaN;
    unknown.note = "unknown metric";
    out.push_back(unknown);
  } else if (metric == kRunsScored) {
    const nlohmann::json n = Member(scenario_summary, "n");
    out = CheckScalarBounds(kRunsScored, n.is_number() ? n.get<double>() : kNaN, bounds);
  } else {
    out = CheckExpectBand(metric, bounds, PooledView(scenario_summary));
  }
  for (BandCheck& check : out) check.metric = "pooled " + check.metric;
  return out;
}

}  // namespace tacsim::metrics
