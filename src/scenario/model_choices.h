#pragma once
// What the model builder asks of the model parameters' enum-like strings (their name tables are
// generated with scenario/model_params.h from its schema).

#include <string_view>

#include "scenario/model_params.h"

namespace tacsim::sim {

/// The isotropic bearing model (`end_effector.ball_bearing_model`): the dry friction is applied
/// as a generalized force (sim/bearing_friction.h), and the ball joints carry no frictionloss.
inline bool IsotropicBearing(std::string_view ball_bearing_model) {
  return ValueOf(kBearingModels, ball_bearing_model) == BearingModel::kIsotropic;
}

}  // namespace tacsim::sim
