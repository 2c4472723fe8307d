#include "metrics/expect_check.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace tacsim::metrics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct ScalarMetric {
  const char* name;
  const char* key;
  const char* sub;  // nullptr: a top-level number
};

constexpr ScalarMetric kScalars[] = {
    {"coverage_pct", "coverage_pct", nullptr},
    {"yaw_error_deg_mean", "yaw_error_deg", "mean"},
    {"yaw_error_deg_min", "yaw_error_deg", "min"},
    {"yaw_error_deg_max", "yaw_error_deg", "max"},
    {"yaw_error_deg_std", "yaw_error_deg", "std"},
    {"yaw_error_deg_n", "yaw_error_deg", "n"},  // in-contact rows: samples received
    {"tcp_error_final_m", "tcp_error_final_m", nullptr},
    {"path_length_true_m", "path_length_true_m", nullptr},
    {"path_length_odom_m", "path_length_odom_m", nullptr},
    {"body_error_m_rms", "body_error_m", "rms"},
    {"t_contact_s", "t_contact_s", nullptr},
    {"t_aligned_s", "t_aligned_s", nullptr},
    {"sim_time_s", "sim_time_s", nullptr},
    // dual-ball runs only (estimator.fusion: dual_ball); absent elsewhere, so a band fails
    {"slip_precision", "slip_detection", "precision"},
    {"slip_recall", "slip_detection", "recall"},
    {"slip_flagged_per_100", "slip_detection", "flagged_per_100"},
    // every run: the path flown against the commanded one, the fed position's error
    {"tcp_tracking_rms_m", "feedback", "tcp_tracking_rms_m"},
    {"tcp_tracking_max_m", "feedback", "tcp_tracking_max_m"},
    {"feedback_body_error_final_m", "feedback", "body_error_final_m"},
};

constexpr const char* kDistributions[] = {"on_track_pct", "off_track_pct"};
constexpr const char* kPercentiles[] = {"p10", "p25", "p50", "p75", "p90"};

// NAME[@LEN][.PCT] of a distribution metric
struct DistributionName {
  std::string name;
  std::string length;      // "" = every length
  std::string percentile;  // "" = p10 and p90 against the lower and upper bound
};

std::optional<DistributionName> ParseDistribution(const std::string& metric) {
  for (const char* name : kDistributions) {
    const std::string base = name;
    if (metric.compare(0, base.size(), base) != 0) continue;
    std::string rest = metric.substr(base.size());
    DistributionName out;
    out.name = base;
    for (const char* p : kPercentiles) {
      const std::string suffix = std::string(".") + p;
      if (rest.size() >= suffix.size() &&
          rest.compare(rest.size() - suffix.size(), suffix.size(), suffix) == 0) {
        out.percentile = p;
        rest.erase(rest.size() - suffix.size());
        break;
      }
    }
    if (rest.empty()) return out;
    if (rest[0] != '@' || rest.size() < 2) return std::nullopt;
    out.length = rest.substr(1);
    char* end = nullptr;
    const double length_m = std::strtod(out.length.c_str(), &end);
    if (end == out.length.c_str() || *end != '\0' || !(length_m > 0.0)) return std::nullopt;
    return out;
  }
  return std::nullopt;
}

const ScalarMetric* FindScalar(const std::string& metric) {
  for (const ScalarMetric& s : kScalars) {
    if (metric == s.name) return &s;
  }
  return nullptr;
}

std::string Num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

double NumberOrNaN(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : kNaN; }

BandCheck Compare(const std::string& label, double value, const char* op, double bound) {
  BandCheck check;
  check.metric = label;
  check.value = value;
  check.bound = std::string(op) + " " + Num(bound);
  if (std::isnan(value)) {
    check.note = "not measured";
    return check;
  }
  const std::string o = op;
  check.pass = o == ">=" ? value >= bound : o == "<=" ? value <= bound : std::abs(value) <= bound;
  return check;
}

// min/max/band of one number
void CheckValue(const std::string& label, double value, const ExpectBounds& b,
                std::vector<BandCheck>* out) {
  if (b.min) out->push_back(Compare(label, value, ">=", *b.min));
  if (b.max) out->push_back(Compare(label, value, "<=", *b.max));
  if (b.band) out->push_back(Compare(label, value, "|x| <=", *b.band));
}

BandCheck Failed(const std::string& label, const std::string& note) {
  BandCheck check;
  check.metric = label;
  check.value = kNaN;
  check.note = note;
  return check;
}

// the length keys of a distribution with at least one segment
std::vector<std::string> MeasuredLengths(const nlohmann::json& distribution,
                                         const std::optional<double>& min_length_m) {
  std::vector<std::string> lengths;
  for (auto it = distribution.begin(); it != distribution.end(); ++it) {
    if (!it.value().is_object() || it.value().value("n", 0) <= 0) continue;
    if (min_length_m && std::strtod(it.key().c_str(), nullptr) < *min_length_m - 1e-9) continue;
    lengths.push_back(it.key());
  }
  return lengths;
}

void CheckDistribution(const DistributionName& d, const ExpectBounds& b, const nlohmann::json& m,
                       std::vector<BandCheck>* out) {
  if (!m.contains(d.name) || !m[d.name].is_object()) {
    out->push_back(Failed(d.name, "not in metrics.json"));
    return;
  }
  const nlohmann::json& distribution = m[d.name];
  std::vector<std::string> lengths;
  if (d.length.empty()) {
    lengths = MeasuredLengths(distribution, b.min_length_m);
  } else {
    // "0.10" and "0.1" name the same length: match numerically
    const double wanted = std::strtod(d.length.c_str(), nullptr);
    for (const std::string& key : MeasuredLengths(distribution, std::nullopt)) {
      if (std::abs(std::strtod(key.c_str(), nullptr) - wanted) < 1e-9) lengths.push_back(key);
    }
  }
  const std::string label_base = d.name + (d.length.empty() ? "" : "@" + d.length);
  if (lengths.empty()) {
    out->push_back(Failed(label_base, d.length.empty() ? "no segments at the lengths checked"
                                                       : "no segments of this length"));
    return;
  }
  const bool has_lower = b.min.has_value() || b.band.has_value();
  const bool has_upper = b.max.has_value() || b.band.has_value();
  const double lower = b.min ? *b.min : b.band ? -*b.band : 0.0;
  const double upper = b.max ? *b.max : b.band ? *b.band : 0.0;
  for (const std::string& length : lengths) {
    const nlohmann::json& stats = distribution[length];
    const std::string label = d.name + "@" + length;
    if (!d.percentile.empty()) {
      CheckValue(label + "." + d.percentile,
                 NumberOrNaN(stats.value(d.percentile, nlohmann::json())), b, out);
      continue;
    }
    if (has_lower) {
      out->push_back(
          Compare(label + ".p10", NumberOrNaN(stats.value("p10", nlohmann::json())), ">=", lower));
    }
    if (has_upper) {
      out->push_back(
          Compare(label + ".p90", NumberOrNaN(stats.value("p90", nlohmann::json())), "<=", upper));
    }
  }
}

// "physical_truth.NAME": NAME scored against the simulation's contact-point truth
constexpr const char kPhysicalPrefix[] = "physical_truth.";
constexpr const char* kPhysicalScalarKeys[] = {"coverage_pct", "yaw_error_deg", "tcp_error_final_m",
                                               "path_length_true_m", "body_error_m"};

// NAME without the prefix when `metric` carries it, else nullopt
std::optional<std::string> PhysicalBase(const std::string& metric) {
  const std::string prefix = kPhysicalPrefix;
  if (metric.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  return metric.substr(prefix.size());
}

bool IsPhysicalScalar(const ScalarMetric& s) {
  for (const char* key : kPhysicalScalarKeys) {
    if (std::string(s.key) == key) return true;
  }
  return false;
}

}  // namespace

bool IsKnownExpectMetric(const std::string& metric) {
  if (const std::optional<std::string> base = PhysicalBase(metric)) {
    const ScalarMetric* s = FindScalar(*base);
    return (s != nullptr && IsPhysicalScalar(*s)) || ParseDistribution(*base).has_value();
  }
  return metric == kMissionOutcomeMetric || FindScalar(metric) != nullptr ||
         ParseDistribution(metric).has_value();
}

const std::vector<std::string>& MissionOutcomeNames() {
  static const std::vector<std::string> kNames = NamesOf(kMissionOutcomes);
  return kNames;
}

std::vector<BandCheck> CheckScalarBounds(const std::string& label, double value,
                                         const ExpectBounds& bounds) {
  std::vector<BandCheck> out;
  CheckValue(label, value, bounds, &out);
  return out;
}

std::optional<BandCheck> CheckMissionOutcome(const nlohmann::json& m, const std::string& expected) {
  if (!m.contains(kMissionOutcomeMetric) || !m[kMissionOutcomeMetric].is_string()) {
    return std::nullopt;
  }
  const std::string outcome = m[kMissionOutcomeMetric].get<std::string>();
  BandCheck check;
  check.metric = kMissionOutcomeMetric;
  check.value = kNaN;
  check.bound = "== " + expected;
  check.pass = outcome == expected;
  check.note = outcome;
  return check;
}

const std::vector<std::string>& ExpectMetricNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const ScalarMetric& s : kScalars) names.push_back(s.name);
    for (const char* d : kDistributions) names.push_back(d);
    names.push_back(kMissionOutcomeMetric);
    for (const ScalarMetric& s : kScalars) {
      if (IsPhysicalScalar(s)) names.push_back(std::string(kPhysicalPrefix) + s.name);
    }
    for (const char* d : kDistributions) names.push_back(std::string(kPhysicalPrefix) + d);
    return names;
  }();
  return kNames;
}

std::vector<BandCheck> CheckExpectBand(const std::string& metric, const ExpectBounds& bounds,
                                       const nlohmann::json& m,
                                       const std::string& expected_outcome) {
  std::vector<BandCheck> out;
  if (const std::optional<std::string> base = PhysicalBase(metric)) {
    if (!IsKnownExpectMetric(metric)) {
      out.push_back(Failed(metric, "unknown metric"));
    } else if (!m.contains("physical_truth") || !m["physical_truth"].is_object()) {
      out.push_back(Failed(metric, "no physical_truth in metrics.json (not a simulated run)"));
    } else {
      out = CheckExpectBand(*base, bounds, m["physical_truth"], expected_outcome);
      for (BandCheck& check : out) check.metric = kPhysicalPrefix + check.metric;
    }
    return out;
  }
  if (metric == kMissionOutcomeMetric) {
    if (std::optional<BandCheck> check = CheckMissionOutcome(m, expected_outcome)) {
      out.push_back(*check);
    } else {
      out.push_back(Failed(metric, "not measured"));
    }
    return out;
  }
  if (const ScalarMetric* s = FindScalar(metric)) {
    double value = kNaN;
    if (m.contains(s->key)) {
      const nlohmann::json& j = m[s->key];
      value = s->sub == nullptr ? NumberOrNaN(j)
              : j.is_object()   ? NumberOrNaN(j.value(s->sub, nlohmann::json()))
                                : kNaN;
    }
    CheckValue(metric, value, bounds, &out);
    return out;
  }
  if (const std::optional<DistributionName> d = ParseDistribution(metric)) {
    CheckDistribution(*d, bounds, m, &out);
    return out;
  }
  out.push_back(Failed(metric, "unknown metric"));
  return out;
}

}  // namespace tacsim::metrics
