#pragma once
// metrics.json (docs/run-folder.md): the metric keys of one run. The run folder and the
// replay add their own header keys (name, seed, status, ...) before these.

#include <nlohmann/json.hpp>
#include <string>

#include "metrics/run_metrics.h"

namespace tacsim::metrics {

/// The JSON key of a segment length: the shortest decimal with at least one digit after the
/// point ("0.05", "0.1", "0.25", "1.0").
std::string LengthKey(double length_m);

/// {"n", "p10", "p25", "p50", "p75", "p90", "outliers"}; percentiles null when n = 0.
nlohmann::ordered_json BoxStatsJson(const BoxStats& stats);

/// The "slip_detection" object: counts, precision and recall (null when undefined).
nlohmann::ordered_json SlipDetectionJson(const SlipDetectionScore& score);

/// Appends t_contact_s, t_aligned_s, path lengths, coverage_pct, yaw_error_deg, on_track_pct,
/// off_track_pct, tcp_error_final_m, body_error_m, then segments (count per length),
/// coverage_sensitivity_pct and metrics_config, then slip_detection when it was scored.
void AppendRunMetricsJson(const RunMetrics& metrics, const MetricsConfig& config,
                          nlohmann::ordered_json* json);

/// Appends "physical_truth": the same scores against the simulation's physical contact-point
/// truth (TruthSource::kPhysical: path_length_true_m, coverage_pct, yaw_error_deg, on_track_pct,
/// off_track_pct, tcp_error_final_m, body_error_m, segments), for a log that holds the truth.
void AppendPhysicalTruthJson(const RunMetrics& physical, nlohmann::ordered_json* json);

}  // namespace tacsim::metrics
