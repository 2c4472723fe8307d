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

bool IsPerSample(FaultType type) {
  return type == FaultType::kTickLoss || type == FaultType::kSampleDrop ||
         type == FaultType::kEncoderReadFailure;
}

}  // namespace tacsim::faults
