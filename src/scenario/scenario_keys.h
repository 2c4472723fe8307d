#pragma once
// Facts about scenario keys that the Serialize lists cannot express: required keys and the valid
// values of the enum-like strings.

#include <string>
#include <string_view>
#include <vector>

namespace tacsim {

/// Keys without a default: a scenario file must give them.
inline bool IsRequiredKey(std::string_view key_path) { return key_path == "name"; }

/// Valid `mission.trajectory.type` values.
inline const std::vector<std::string>& TrajectoryTypes() {
  static const std::vector<std::string> kTypes = {"line", "sine", "circle", "rectangle"};
  return kTypes;
}

/// Valid `faults[].type` values.
inline const std::vector<std::string>& FaultTypes() {
  static const std::vector<std::string> kTypes = {
      "slip",         "tick_loss",   "sample_drop",  "encoder_read_failure",
      "contact_loss", "sensor_bias", "mocap_dropout"};
  return kTypes;
}

/// Valid `faults[].anchor` values.
inline const std::vector<std::string>& FaultAnchors() {
  static const std::vector<std::string> kAnchors = {"run", "contact", "path_start"};
  return kAnchors;
}

/// Valid `faults[].ball` values.
inline const std::vector<std::string>& FaultBalls() {
  static const std::vector<std::string> kBalls = {"x19", "x13", "both"};
  return kBalls;
}

/// Valid `estimator.fusion` values.
inline const std::vector<std::string>& FusionModes() {
  static const std::vector<std::string> kModes = {"none", "dual_ball"};
  return kModes;
}

/// Valid `end_effector.ball_bearing_model` values.
inline const std::vector<std::string>& BearingModels() {
  static const std::vector<std::string> kModels = {"per_dof", "isotropic"};
  return kModels;
}

/// Valid `mission.feedback` values.
inline const std::vector<std::string>& FeedbackModes() {
  static const std::vector<std::string> kModes = {"mocap", "tactile"};
  return kModes;
}

/// Valid `estimator.attitude_pairing` values.
inline const std::vector<std::string>& AttitudePairings() {
  static const std::vector<std::string> kPairings = {"held", "window_mean"};
  return kPairings;
}

/// Valid `paper_set` values ("" = not a paper set).
inline const std::vector<std::string>& PaperSets() {
  static const std::vector<std::string> kSets = {"set1", "set2", "set3", "set4", "set5"};
  return kSets;
}

}  // namespace tacsim
