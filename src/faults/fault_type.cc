#include "faults/fault_type.h"

#include <stdexcept>

namespace tacsim::faults {

FaultType ParseFaultType(const std::string& name) {
  if (name == "slip") return FaultType::kSlip;
  if (name == "tick_loss") return FaultType::kTickLoss;
  if (name == "sample_drop") return FaultType::kSampleDrop;
  if (name == "encoder_read_failure") return FaultType::kEncoderReadFailure;
  if (name == "contact_loss") return FaultType::kContactLoss;
  if (name == "sensor_bias") return FaultType::kSensorBias;
  if (name == "mocap_dropout") return FaultType::kMocapDropout;
  throw std::invalid_argument("unknown fault type '" + name + "'");
}

const char* ToString(FaultType type) {
  switch (type) {
    case FaultType::kSlip:
      return "slip";
    case FaultType::kTickLoss:
      return "tick_loss";
    case FaultType::kSampleDrop:
      return "sample_drop";
    case FaultType::kEncoderReadFailure:
      return "encoder_read_failure";
    case FaultType::kContactLoss:
      return "contact_loss";
    case FaultType::kSensorBias:
      return "sensor_bias";
    case FaultType::kMocapDropout:
      return "mocap_dropout";
  }
  return "?";
}

FaultAnchor ParseFaultAnchor(const std::string& name) {
  if (name == "run") return FaultAnchor::kRun;
  if (name == "contact") return FaultAnchor::kContact;
  if (name == "path_start") return FaultAnchor::kPathStart;
  throw std::invalid_argument("unknown fault anchor '" + name + "'");
}

const char* ToString(FaultAnchor anchor) {
  switch (anchor) {
    case FaultAnchor::kRun:
      return "run";
    case FaultAnchor::kContact:
      return "contact";
    case FaultAnchor::kPathStart:
      return "path_start";
  }
  return "?";
}

FaultBall ParseFaultBall(const std::string& name) {
  if (name == "x19") return FaultBall::kX19;
  if (name == "x13") return FaultBall::kX13;
  if (name == "both") return FaultBall::kBoth;
  throw std::invalid_argument("unknown fault ball '" + name + "'");
}

const char* ToString(FaultBall ball) {
  switch (ball) {
    case FaultBall::kX19:
      return "x19";
    case FaultBall::kX13:
      return "x13";
    case FaultBall::kBoth:
      return "both";
  }
  return "?";
}

bool Includes(FaultBall ball, int index) {
  return ball == FaultBall::kBoth ||
         (index == 0 ? ball == FaultBall::kX19 : ball == FaultBall::kX13);
}

bool IsPerSample(FaultType type) {
  return type == FaultType::kTickLoss || type == FaultType::kSampleDrop ||
         type == FaultType::kEncoderReadFailure;
}

}  // namespace tacsim::faults
