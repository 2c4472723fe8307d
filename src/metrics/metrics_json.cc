#include "metrics/metrics_json.h"

#include <cstdio>
#include <cstdlib>

namespace tacsim::metrics {
namespace {

using Json = nlohmann::ordered_json;

Json NullIfNegative(double t_s) { return t_s >= 0.0 ? Json(t_s) : Json(nullptr); }

}  // namespace

std::string LengthKey(double length_m) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof(text), "%.*f", digits, length_m);
    if (std::strtod(text, nullptr) == length_m) break;
  }
  // trim trailing zeros but keep one digit after the point
  std::string key = text;
  while (key.size() > 2 && key.back() == '0' && key[key.size() - 2] != '.') key.pop_back();
  return key;
}

Json BoxStatsJson(const BoxStats& s) {
  Json j;
  j["n"] = s.count;
  if (s.count == 0) {
    for (const char* key : {"p10", "p25", "p50", "p75", "p90"}) j[key] = nullptr;
  } else {
    j["p10"] = s.p10;
    j["p25"] = s.p25;
    j["p50"] = s.p50;
    j["p75"] = s.p75;
    j["p90"] = s.p90;
  }
  j["outliers"] = s.outliers;
  return j;
}

Json YawErrorJson(const Stats& s) {
  return {{"mean", s.mean}, {"min", s.min}, {"max", s.max}, {"std", s.std}, {"n", s.count}};
}

Json BodyErrorJson(const RunMetrics& m) {
  return {{"x_mean", m.body_error_x_mean_m},
          {"y_mean", m.body_error_y_mean_m},
          {"z_mean", m.body_error_z_mean_m},
          {"rms", m.body_error_rms_m}};
}

// on_track_pct, off_track_pct and the segment counts, keyed by length
void AppendTrackErrors(const RunMetrics& m, Json* on, Json* off, Json* counts) {
  *on = Json::object();
  *off = Json::object();
  *counts = Json::object();
  for (const TrackErrorSummary& s : m.track_errors) {
    const std::string key = LengthKey(s.length_m);
    (*on)[key] = BoxStatsJson(s.on_track_pct);
    (*off)[key] = BoxStatsJson(s.off_track_pct);
    (*counts)[key] = s.segments;
  }
}

Json SlipDetectionJson(const SlipDetectionScore& s) {
  const auto null_if_undefined = [](double x) { return x < 0.0 ? Json(nullptr) : Json(x); };
  return Json{{"truth_speed_mps", s.truth_speed_mps},
              {"samples", s.samples},
              {"true_positive", s.true_positive},
              {"false_positive", s.false_positive},
              {"false_negative", s.false_negative},
              {"ball_correct", s.ball_correct},
              {"precision", null_if_undefined(s.precision)},
              {"recall", null_if_undefined(s.recall)},
              {"flagged_per_100", s.flagged_per_100}};
}

void AppendRunMetricsJson(const RunMetrics& m, const MetricsConfig& config, Json* json) {
  Json& j = *json;
  j["t_contact_s"] = NullIfNegative(m.t_contact_s);
  j["t_aligned_s"] = NullIfNegative(m.t_aligned_s);
  j["path_length_true_m"] = m.path_length_true_m;
  j["path_length_odom_m"] = m.path_length_odom_m;
  j["coverage_pct"] = m.coverage_pct;
  j["yaw_error_deg"] = YawErrorJson(m.yaw_error_deg);
  Json on, off, counts;
  AppendTrackErrors(m, &on, &off, &counts);
  j["on_track_pct"] = on;
  j["off_track_pct"] = off;
  j["tcp_error_final_m"] = m.tcp_error_final_m;
  j["body_error_m"] = BodyErrorJson(m);
  j["segments"] = counts;
  Json sensitivity = Json::object();
  for (const CoverageSensitivity& s : m.coverage_sensitivity) {
    sensitivity["min_ratio_" + LengthKey(s.min_ratio)] = s.coverage_pct;
  }
  j["coverage_sensitivity_pct"] = sensitivity;
  Json lengths = Json::array();
  for (double l : config.segment_lengths_m) lengths.push_back(l);
  j["metrics_config"] = {
      {"segment_lengths_m", lengths},
      {"segmentation",
       "consecutive segments of constant true wall-plane path length, trailing "
       "partial dropped"},
      {"error_unit", "percent of the segment's true path length"},
      {"off_track_sign",
       "positive = estimate turned counter-clockwise about +y_S (seen from "
       "the UAV)"},
      {"percentiles", "linear interpolation between closest ranks; outliers beyond 1.5 IQR"},
      {"coverage",
       {{"window_m", config.coverage.window_m},
        {"min_compression_m", config.coverage.min_compression_m},
        {"min_ratio", config.coverage.min_ratio}}}};
  if (m.has_slip_detection) j["slip_detection"] = SlipDetectionJson(m.slip_detection);
  const FeedbackScore& f = m.feedback;
  j["feedback"] = {{"source", f.tactile ? "tactile" : "mocap"},
                   {"tcp_tracking_rms_m", f.tcp_tracking_rms_m},
                   {"tcp_tracking_max_m", f.tcp_tracking_max_m},
                   {"tracking_rows", f.tracking_rows},
                   {"body_error_final_m", f.body_error_final_m},
                   {"odometry_body_error_final_m", f.odometry_body_error_final_m}};
}

void AppendPhysicalTruthJson(const RunMetrics& m, Json* json) {
  Json on, off, counts;
  AppendTrackErrors(m, &on, &off, &counts);
  (*json)["physical_truth"] = {
      {"truth",
       "simulation only: the true wall pose and the simulated sensing-ball tip (where it "
       "touches the wall), S at the tip at t_c; no motion-capture noise"},
      {"path_length_true_m", m.path_length_true_m},
      {"coverage_pct", m.coverage_pct},
      {"yaw_error_deg", YawErrorJson(m.yaw_error_deg)},
      {"on_track_pct", on},
      {"off_track_pct", off},
      {"tcp_error_final_m", m.tcp_error_final_m},
      {"body_error_m", BodyErrorJson(m)},
      {"segments", counts}};
}

}  // namespace tacsim::metrics
