#pragma once
// Evaluation of a scenario's `expect:` bands against a run's metrics.json (`tacsim check`).
//
// A band names a metric and bounds it:
//   scalars        coverage_pct, yaw_error_deg_{mean,min,max,std}, tcp_error_final_m,
//                  path_length_true_m, path_length_odom_m, body_error_m_rms, t_contact_s,
//                  t_aligned_s, sim_time_s
//                  {min, max}: min <= value <= max; {band: b}: |value| <= b
//   distributions  on_track_pct, off_track_pct (paper Fig. 6, per segment length)
//                  NAME           p10 >= lower and p90 <= upper at every length with segments
//                  NAME@0.1       the same at one length
//                  NAME.p50       one percentile (p10 p25 p50 p75 p90) at every length, bounded
//                                 like a scalar
//                  NAME@0.1.p90   one percentile at one length
//                  lower = min or -band, upper = max or band; min_length_m skips the
//                  shorter segment lengths.
//   outcome        mission_outcome: NAME (short for {equals: NAME}): the run's mission outcome
//                  must be NAME. Without it every run must be "completed" (CheckMissionOutcome).

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/named_values.h"
#include "metrics/mission_outcomes.h"

namespace tacsim::metrics {

inline constexpr const char* kMissionOutcomeMetric = "mission_outcome";

/// The names of kMissionOutcomes, in table order.
const std::vector<std::string>& MissionOutcomeNames();

struct ExpectBounds {
  std::optional<double> min;
  std::optional<double> max;
  std::optional<double> band;
  std::optional<double> min_length_m;  ///< distributions: skip shorter segment lengths
};

/// One evaluated bound: what was compared, the measured value and the verdict.
struct BandCheck {
  std::string metric;  ///< e.g. "on_track_pct@0.1.p90"
  double value = 0.0;  ///< measured (NaN when not measured)
  std::string bound;   ///< e.g. "<= 5"
  bool pass = false;
  std::string note;  ///< why it failed without a value ("not measured", ...)
};

/// True when `metric` is a name the evaluator knows (see the header comment).
bool IsKnownExpectMetric(const std::string& metric);
/// The valid names without the distribution suffixes, for messages.
const std::vector<std::string>& ExpectMetricNames();

/// Every bound of `metric` evaluated on `metrics_json` (the layout of metrics_json.h). An
/// unknown metric gives one failed check saying so.
/// `expected_outcome` is the outcome a mission_outcome band names (ignored by the others).
std::vector<BandCheck> CheckExpectBand(const std::string& metric, const ExpectBounds& bounds,
                                       const nlohmann::json& metrics_json,
                                       const std::string& expected_outcome = "");

/// The min/max/band bounds of one number labelled `label` (NaN: failed, "not measured").
std::vector<BandCheck> CheckScalarBounds(const std::string& label, double value,
                                         const ExpectBounds& bounds);

/// The implicit outcome check of a run without a mission_outcome band: the mission must have
/// completed. nullopt for a metrics.json that predates mission_outcome.
std::optional<BandCheck> CheckMissionOutcome(const nlohmann::json& metrics_json,
                                             const std::string& expected = "completed");

}  // namespace tacsim::metrics
