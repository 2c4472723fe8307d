#pragma once
// Helpers for the scenario tests: the documented example scenario, error capture, and an exact
// field-by- field flattening (hex floats) for equality checks.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario_io.h"

namespace tacsim::test {

/// The documented example scenario, verbatim.
inline constexpr char kDesignExample[] = R"(name: set2_line_0deg            # required
seed: 1                         # random seed of the run
trials: 8                       # how many seeded runs a batch makes of this file (seed, seed+1, ...)
duration_s: 120                 # hard stop of the simulation
wall:
  yaw_deg: 0                    # nominal wall angle
  position_m: [0.0, 2.0]
  friction: 0.8                 # ball-wall sliding friction
randomize:                      # per-trial variation, drawn from the run's seed
  wall_yaw_deg: 0.0             # +- uniform jitter added to wall.yaw_deg
  initial_yaw_deg: 0.0          # +- uniform jitter of the UAV heading at take-off
mission:
  alignment: true               # 2-point yaw alignment (paper eq 11-13)
  distance_control: true        # PID on the linear compliance (paper IV-B)
  trajectory:
    type: line                  # line | sine | circle | rectangle
    speed_mps: 0.1
    length_m: 1.0               # along the wall (line, sine)
    direction_deg: 0            # line direction in the wall plane, 0 = wall x (left), 90 = up
    amplitude_m: 0.2            # sine
    wavelength_m: 1.0           # sine
sensors:
  trackball: {rate_hz: 20, counts_per_rev: 425, ball_diameter_m: 0.019}
  encoders:  {rate_hz: 25}
  mocap:     {rate_hz: 120}
estimator:
  k_scale: 1.0                  # trackball constant k = k_scale * pi * D / counts_per_rev
  phi_offset_deg: 0.0           # systematic EE-IMU heading offset correction
  median_window: 1              # 1 = off, 3 = the paper's 3-sample median
faults:                         # list; empty = nominal
  - {type: slip, start_s: 40, end_s: 43, severity: 0.8}     # severity = share of motion lost
  - {type: tick_loss, probability: 0.05}                     # share of trackball count increments lost
  - {type: encoder_read_failure, probability: 0.01}
expect:                         # optional regression bands, checked by `tacsim check`
  coverage_pct: {min: 90}
  on_track_pct: {band: 5}       # p10 and p90 inside +-band for every reported segment length
  off_track_pct: {band: 2.5}
  yaw_error_deg_mean: {min: -6, max: 6}
)";

/// The file name used for in-memory scenarios in the tests.
inline constexpr char kFile[] = "bad.yaml";

/// The ScenarioError of loading `yaml` (a test failure when it loads).
inline ScenarioError LoadFailure(const std::string& yaml,
                                 const std::vector<std::string>& overrides = {}) {
  try {
    LoadScenarioString(yaml, kFile, overrides);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "the scenario loaded, but an error was expected:\n" << yaml;
  return ScenarioError({});
}

/// what() of LoadFailure.
inline std::string LoadError(const std::string& yaml,
                             const std::vector<std::string>& overrides = {}) {
  return LoadFailure(yaml, overrides).what();
}

/// "name: t\n" followed by `body`.
inline std::string Named(const std::string& body) { return "name: t\n" + body; }

/// Flattens a Serialize struct into (key path, exact text) pairs: doubles as hex floats, so two
/// flattenings are equal exactly when every field is bit-identical.
class FieldList {
 public:
  using Fields = std::vector<std::pair<std::string, std::string>>;

  FieldList(std::string prefix, Fields* out) : prefix_(std::move(prefix)), out_(out) {}

  template <typename T>
  void Visit(const char* key, T* field, const char* /* doc */) {
    Add(prefix_.empty() ? std::string(key) : prefix_ + "." + key, *field, out_);
  }

  template <typename T>
  static Fields Of(const T& value) {
    Fields fields;
    AddStruct("", value, &fields);
    return fields;
  }

 private:
  template <typename T>
  static void AddStruct(const std::string& prefix, const T& value, Fields* out) {
    T copy = value;
    FieldList archive(prefix, out);
    copy.Serialize(&archive);
  }
  static std::string Hex(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%a", value);
    return buffer;
  }
  static void Add(const std::string& path, bool value, Fields* out) {
    out->emplace_back(path, value ? "true" : "false");
  }
  static void Add(const std::string& path, int value, Fields* out) {
    out->emplace_back(path, "int " + std::to_string(value));
  }
  static void Add(const std::string& path, int64_t value, Fields* out) {
    out->emplace_back(path, "int64 " + std::to_string(value));
  }
  static void Add(const std::string& path, double value, Fields* out) {
    out->emplace_back(path, Hex(value));
  }
  static void Add(const std::string& path, const std::string& value, Fields* out) {
    out->emplace_back(path, "'" + value + "'");
  }
  static void Add(const std::string& path, const std::optional<double>& value, Fields* out) {
    out->emplace_back(path, value ? Hex(*value) : "nullopt");
  }
  template <size_t N>
  static void Add(const std::string& path, const std::array<double, N>& value, Fields* out) {
    for (size_t i = 0; i < N; ++i) Add(path + "[" + std::to_string(i) + "]", value[i], out);
  }
  template <typename T>
  static void Add(const std::string& path, const std::vector<T>& value, Fields* out) {
    out->emplace_back(path, "size " + std::to_string(value.size()));
    for (size_t i = 0; i < value.size(); ++i) {
      AddStruct(path + "[" + std::to_string(i) + "]", value[i], out);
    }
  }
  template <typename T>
  static void Add(const std::string& path, const std::map<std::string, T>& value, Fields* out) {
    out->emplace_back(path, "size " + std::to_string(value.size()));
    for (const auto& [name, element] : value) AddStruct(path + "." + name, element, out);
  }
  template <typename T>
  static void Add(const std::string& path, const T& value, Fields* out) {
    AddStruct(path, value, out);
  }

  std::string prefix_;
  Fields* out_;
};

}  // namespace tacsim::test
