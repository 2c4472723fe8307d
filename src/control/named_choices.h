#pragma once
// Name tables (core/named_values.h) of the mission's enum-like string parameters: the scenario
// validation, `tacsim keys` and the code that interprets the strings read these rows.

#include <array>
#include <optional>
#include <string_view>

#include "core/named_values.h"

namespace tacsim::control {

/// `mission.feedback`: the flight controller's position feedback.
enum class FeedbackMode {
  kMocap,    ///< motion capture throughout (paper)
  kTactile,  ///< motion capture until the first stable contact, then the tactile-inertial filter
};

inline constexpr std::array<NamedValue<FeedbackMode>, 2> kFeedbackModes = {{
    {FeedbackMode::kMocap, "mocap", "paper"},
    {FeedbackMode::kTactile, "tactile",
     "mocap until the first contact, then the tactile-inertial estimator"},
}};
static_assert(RowsAreIndexed(kFeedbackModes), "kFeedbackModes: one row per FeedbackMode");

/// `mission.approach_heading`: the body yaw the approach flies.
enum class ApproachHeading {
  kNominal,  ///< vehicle.start_yaw_deg (take-off heading jitter flown out in the climb)
  kTakeoff,  ///< the heading the vehicle stood at
};

inline constexpr std::array<NamedValue<ApproachHeading>, 2> kApproachHeadings = {{
    {ApproachHeading::kNominal, "nominal",
     "the approach flies vehicle.start_yaw_deg (take-off heading jitter flown out in the climb)"},
    {ApproachHeading::kTakeoff, "takeoff", "the heading the vehicle stood at"},
}};
static_assert(RowsAreIndexed(kApproachHeadings), "kApproachHeadings: one row per ApproachHeading");

/// The mode named `name`, nullopt for an unknown name.
inline std::optional<FeedbackMode> ParseFeedbackMode(std::string_view name) {
  return ValueOf(kFeedbackModes, name);
}
inline const char* ToString(FeedbackMode mode) { return NameOf(kFeedbackModes, mode); }

/// The heading named `name`, nullopt for an unknown name.
inline std::optional<ApproachHeading> ParseApproachHeading(std::string_view name) {
  return ValueOf(kApproachHeadings, name);
}
inline const char* ToString(ApproachHeading heading) { return NameOf(kApproachHeadings, heading); }

}  // namespace tacsim::control
