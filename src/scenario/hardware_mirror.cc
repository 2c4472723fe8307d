#include "scenario/hardware_mirror.h"

#include <cstdio>
#include <string>

#include "scenario/yaml_format.h"

namespace tacsim {
namespace {

// one onboard key that mirrors a sensor key
template <typename T>
void Mirror(const char* estimator_key, T* onboard, const char* sensor_key, T sensor,
            const KeyLocations& found, std::vector<Diagnostic>* warnings) {
  const SourceLocation* explicit_at = found.Find(estimator_key);
  if (explicit_at == nullptr) {
    if (sensor > 0) *onboard = sensor;  // an invalid sensor value is reported by validation
    return;
  }
  if (*onboard == sensor || !(sensor > 0) || !(*onboard > 0)) return;
  const double scale = static_cast<double>(sensor) / static_cast<double>(*onboard);
  const bool is_counts = std::string(estimator_key).find("counts") != std::string::npos;
  // odometry distance ~ D / N: a larger onboard N reads shorter, a larger onboard D longer
  const double odometry_scale = is_counts ? scale : 1.0 / scale;
  char scale_text[32];
  std::snprintf(scale_text, sizeof(scale_text), "%.4g", odometry_scale);
  warnings->push_back(Diagnostic{
      *explicit_at, estimator_key,
      "warning: " + FormatNumber(static_cast<double>(*onboard)) + " differs from " + sensor_key +
          " = " + FormatNumber(static_cast<double>(sensor)) + ": the odometry reads " + scale_text +
          " x the distance rolled (leave the key out to follow the "
          "sensor)"});
}

}  // namespace

std::vector<Diagnostic> MirrorHardwareConstants(Scenario* scenario, const KeyLocations& found) {
  std::vector<Diagnostic> warnings;
  const sensors::TrackballParams& sensor = scenario->sensors.trackball;
  estimator::EstimatorParams& onboard = scenario->estimator;
  Mirror("estimator.counts_per_rev", &onboard.counts_per_rev, "sensors.trackball.counts_per_rev",
         sensor.counts_per_rev, found, &warnings);
  Mirror("estimator.ball_diameter_m", &onboard.ball_diameter_m, "sensors.trackball.ball_diameter_m",
         sensor.ball_diameter_m, found, &warnings);
  Mirror("estimator.second_counts_per_rev", &onboard.second_counts_per_rev,
         "sensors.trackball.second_counts_per_rev", sensor.second_counts_per_rev, found, &warnings);
  Mirror("estimator.second_ball_diameter_m", &onboard.second_ball_diameter_m,
         "sensors.trackball.second_ball_diameter_m", sensor.second_ball_diameter_m, found,
         &warnings);
  return warnings;
}

}  // namespace tacsim
