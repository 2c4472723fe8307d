#pragma once
// Facts about scenario keys that the Serialize lists cannot express: required keys and the valid
// values of the enum-like strings. The values come from the name tables (core/named_values.h)
// next to their enums; the tables of parameters whose structs have no table of their own are
// here.

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "control/mission_params.h"
#include "control/trajectory.h"
#include "core/named_values.h"
#include "estimator/estimator_params.h"
#include "faults/fault_type.h"
#include "scenario/model_params.h"

namespace tacsim {

/// Keys without a default: a scenario file must give them.
inline bool IsRequiredKey(std::string_view key_path) { return key_path == "name"; }

/// `paper_set` values ("" = not a paper set): the sets of the paper's Table II.
inline constexpr std::array<NamedChoice, 5> kPaperSets = {{
    {"set1", ""},
    {"set2", ""},
    {"set3", ""},
    {"set4", ""},
    {"set5", ""},
}};

/// A scenario key whose value must be a name of a table.
struct ChoiceKey {
  const char* key_path;  ///< e.g. "faults[].type" (lists as [], maps as .<name>)
  const char* what;      ///< in messages: "unknown <what> 'x'; valid values: ..."
  std::vector<std::string> names;
};

/// Every enum-like string key of the scenario with its valid values, in table order (the
/// validation's lists, did-you-mean candidates and the tests that pin `tacsim keys` to them).
inline const std::vector<ChoiceKey>& ChoiceKeys() {
  static const std::vector<ChoiceKey> kKeys = {
      {"paper_set", "paper set", NamesOf(kPaperSets)},
      {"end_effector.ball_bearing_model", "bearing model", NamesOf(sim::kBearingModels)},
      {"estimator.tilt_source", "tilt source", NamesOf(estimator::kTiltSources)},
      {"estimator.attitude_pairing", "attitude pairing", NamesOf(estimator::kAttitudePairings)},
      {"estimator.fusion", "fusion mode", NamesOf(estimator::kFusionModes)},
      {"mission.feedback", "feedback mode", NamesOf(control::kFeedbackModes)},
      {"mission.approach_heading", "approach heading", NamesOf(control::kApproachHeadings)},
      {"mission.trajectory.type", "trajectory type", NamesOf(control::kTrajectoryTypes)},
      {"faults[].type", "fault type", NamesOf(faults::kFaultTypes)},
      {"faults[].anchor", "fault anchor", NamesOf(faults::kFaultAnchors)},
      {"faults[].ball", "fault ball", NamesOf(faults::kFaultBalls)},
  };
  return kKeys;
}

/// The ChoiceKey of `key_path` (as listed in ChoiceKeys); throws std::out_of_range for a key
/// that takes no named value.
inline const ChoiceKey& ChoiceKeyOf(std::string_view key_path) {
  for (const ChoiceKey& key : ChoiceKeys()) {
    if (key_path == key.key_path) return key;
  }
  throw std::out_of_range("no named values for key '" + std::string(key_path) + "'");
}

}  // namespace tacsim
