#pragma once
// Assembles the MJCF of a run from the model pieces in models/ and the scenario's vehicle,
// end-effector, wall and physics parameters.

#include <string>
#include <utility>
#include <vector>

#include "core/kinematics.h"
#include "scenario/model_params.h"

namespace tacsim::sim {

struct ModelSpec {
  PhysicsParams physics;
  VehicleParams vehicle;
  EndEffectorParams end_effector;
  WallParams wall;
  EeGeometry geometry;
  double sensing_ball_diameter_m = 0.019;
  double second_ball_diameter_m = 0.013;
  /// folder holding tactile_quad.xml and wall.xml; empty = DefaultModelDir() (sim/share_dir.h)
  std::string model_dir;
};

/// Fills the {{key}} markers of the model pieces. Throws std::runtime_error naming the file when a
/// piece is missing or a marker has no value.
std::string BuildModelXml(const ModelSpec& spec);

/// Replaces every {{key}} in `text`; throws on a marker without a value (names `source`).
std::string FillTemplate(const std::string& text,
                         const std::vector<std::pair<std::string, std::string>>& values,
                         const std::string& source);

}  // namespace tacsim::sim
