#pragma once
// The fault types of the scenario's `faults[].type`.

#include <string>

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

/// What a fault window's start_s and end_s count from (`faults[].anchor`).
enum class FaultAnchor {
  kRun,        ///< t = 0
  kContact,    ///< the first stable contact (t_c)
  kPathStart,  ///< the trajectory starts (FOLLOW begins)
};
constexpr int kFaultAnchorCount = 3;

/// Parses a `faults[].anchor` string; throws std::invalid_argument on an unknown one.
FaultAnchor ParseFaultAnchor(const std::string& name);
const char* ToString(FaultAnchor anchor);

/// Which trackball a slip fault acts on (`faults[].ball`).
enum class FaultBall {
  kX19,   ///< the 19 mm sensing ball (the odometry's)
  kX13,   ///< the 13 mm second ball
  kBoth,  ///< both balls, with the same traction-loss cycle
};

/// Parses a `faults[].ball` string; throws std::invalid_argument on an unknown one.
FaultBall ParseFaultBall(const std::string& name);
const char* ToString(FaultBall ball);
/// True when `ball` includes trackball `index` (0 = X19, 1 = X13).
bool Includes(FaultBall ball, int index);

/// Parses a `faults[].type` string; throws std::invalid_argument on an unknown one.
FaultType ParseFaultType(const std::string& name);
const char* ToString(FaultType type);
/// True for the types drawn per sample with `probability`.
bool IsPerSample(FaultType type);

}  // namespace tacsim::faults
