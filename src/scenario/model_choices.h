#pragma once
// Name tables (core/named_values.h) of the model parameters' enum-like strings (model_params.yaml
// names them as its fields' `choices`), and what the model builder asks of them.

#include <array>
#include <string_view>

#include "core/named_values.h"

namespace tacsim::sim {

/// `end_effector.ball_bearing_model`: how the trackballs' bearing friction acts.
enum class BearingModel { kIsotropic, kPerDof };
inline constexpr std::array<NamedValue<BearingModel>, 2> kBearingModels = {{
    {BearingModel::kIsotropic, "isotropic", "opposite the ball's rotation relative to the plate"},
    {BearingModel::kPerDof, "per_dof",
     "a frictionloss on each ball joint axis, turning with the ball: spins the ball on turning "
     "paths; the default until 2026-12-20"},
}};
static_assert(RowsAreIndexed(kBearingModels), "kBearingModels: one row per BearingModel");

/// The isotropic bearing model (`end_effector.ball_bearing_model`): the dry friction is applied
/// as a generalized force (sim/bearing_friction.h), and the ball joints carry no frictionloss.
inline bool IsotropicBearing(std::string_view ball_bearing_model) {
  return ValueOf(kBearingModels, ball_bearing_model) == BearingModel::kIsotropic;
}

}  // namespace tacsim::sim
