#pragma once
// The fault types of the scenario's `faults[].type`, with their name tables (core/named_values.h):
// parsing, ToString, the scenario validation, the did-you-mean suggestions and `tacsim keys` all
// read the tables below. A new fault type is an enum value, a row of kFaultTypes and its
// behaviour in FaultInjector (Update and Describe).

#include <array>
#include <string>

#include "core/named_values.h"

namespace tacsim::faults {

enum class FaultType {
  kSlip,                ///< a trackball slides (physics: intermittent traction loss)
  kTickLoss,            ///< trackball count increments lost, per physics step
  kSampleDrop,          ///< whole trackball samples lost in transport, per sample
  kEncoderReadFailure,  ///< rotary read returns raw 0, per joint message
  kContactLoss,         ///< push-off force away from the wall for the window
  kSensorBias,          ///< constant phi_IMU offset and trackball scale error for the window
  kMocapDropout,        ///< no motion-capture sample (body or wall) reaches the vehicle
};

/// A row of kFaultTypes.
struct FaultTypeInfo {
  FaultType value;
  const char* name;  ///< `faults[].type` spelling, also in events.csv
  const char* doc;
  /// Drawn per sample with `probability` (the others act for the whole window).
  bool per_sample;
};

/// Every fault type, in the order `tacsim keys` and the validation list them.
inline constexpr std::array<FaultTypeInfo, 7> kFaultTypes = {{
    {FaultType::kSlip, "slip", "a trackball slides (intermittent traction loss)", false},
    {FaultType::kTickLoss, "tick_loss", "trackball count increments lost, per physics step", true},
    {FaultType::kSampleDrop, "sample_drop", "whole trackball samples lost in transport", true},
    {FaultType::kEncoderReadFailure, "encoder_read_failure",
     "the rotary read returns raw 0, per joint message", true},
    {FaultType::kContactLoss, "contact_loss", "push-off force away from the wall", false},
    {FaultType::kSensorBias, "sensor_bias", "phi_IMU offset and trackball scale error", false},
    {FaultType::kMocapDropout, "mocap_dropout", "no motion-capture sample reaches the vehicle",
     false},
}};
static_assert(RowsAreIndexed(kFaultTypes), "kFaultTypes: one row per FaultType, in enum order");

/// What a fault window's start_s and end_s count from (`faults[].anchor`).
enum class FaultAnchor {
  kRun,        ///< t = 0
  kContact,    ///< the first stable contact (t_c)
  kPathStart,  ///< the trajectory starts (FOLLOW begins)
};

/// `faults[].anchor` names; the docs are those `tacsim keys` shows.
inline constexpr std::array<NamedValue<FaultAnchor>, 3> kFaultAnchors = {{
    {FaultAnchor::kRun, "run", "t = 0"},
    {FaultAnchor::kContact, "contact", "first stable contact"},
    {FaultAnchor::kPathStart, "path_start", "the trajectory starts"},
}};
static_assert(RowsAreIndexed(kFaultAnchors), "kFaultAnchors: one row per FaultAnchor, in order");
constexpr int kFaultAnchorCount = static_cast<int>(kFaultAnchors.size());

/// Parses a `faults[].anchor` string; throws std::invalid_argument on an unknown one.
FaultAnchor ParseFaultAnchor(const std::string& name);
const char* ToString(FaultAnchor anchor);

/// Which trackball a slip fault acts on (`faults[].ball`).
enum class FaultBall {
  kX19,   ///< the 19 mm sensing ball (the odometry's)
  kX13,   ///< the 13 mm second ball
  kBoth,  ///< both balls, with the same traction-loss cycle
};

/// `faults[].ball` names; the docs are those `tacsim keys` shows.
inline constexpr std::array<NamedValue<FaultBall>, 3> kFaultBalls = {{
    {FaultBall::kX19, "x19", "sensing"},
    {FaultBall::kX13, "x13", ""},
    {FaultBall::kBoth, "both", ""},
}};
static_assert(RowsAreIndexed(kFaultBalls), "kFaultBalls: one row per FaultBall, in enum order");

/// Parses a `faults[].ball` string; throws std::invalid_argument on an unknown one.
FaultBall ParseFaultBall(const std::string& name);
const char* ToString(FaultBall ball);
/// True when `ball` includes trackball `index` (0 = X19, 1 = X13).
bool Includes(FaultBall ball, int index);

/// Parses a `faults[].type` string; throws std::invalid_argument on an unknown one.
FaultType ParseFaultType(const std::string& name);
const char* ToString(FaultType type);
/// True for the types drawn per sample with `probability` (FaultTypeInfo::per_sample).
bool IsPerSample(FaultType type);

}  // namespace tacsim::faults
