#include "control/mission_types.h"

namespace tacsim::control {

const char* ToString(MissionState state) {
  switch (state) {
    case MissionState::kIdle:
      return "IDLE";
    case MissionState::kTakeoff:
      return "TAKEOFF";
    case MissionState::kApproach:
      return "APPROACH";
    case MissionState::kContact:
      return "CONTACT";
    case MissionState::kAlign:
      return "ALIGN";
    case MissionState::kFollow:
      return "FOLLOW";
    case MissionState::kLostContact:
      return "LOST_CONTACT";
    case MissionState::kDepart:
      return "DEPART";
    case MissionState::kLand:
      return "LAND";
    case MissionState::kDone:
      return "DONE";
  }
  return "?";
}

const char* ToString(MissionEventType type) {
  switch (type) {
    case MissionEventType::kStateChanged:
      return "state_changed";
    case MissionEventType::kContactDetected:
      return "contact_detected";
    case MissionEventType::kAligned:
      return "aligned";
    case MissionEventType::kTrajectoryStarted:
      return "trajectory_started";
    case MissionEventType::kTrajectoryFinished:
      return "trajectory_finished";
    case MissionEventType::kContactLost:
      return "contact_lost";
    case MissionEventType::kContactRegained:
      return "contact_regained";
    case MissionEventType::kApproachTimeout:
      return "approach_timeout";
    case MissionEventType::kAlignTimeout:
      return "align_timeout";
    case MissionEventType::kRecoveryFailed:
      return "recovery_failed";
    case MissionEventType::kApproachTurn:
      return "approach_turn";
    case MissionEventType::kApproachTurnReversed:
      return "approach_turn_reversed";
  }
  return "?";
}

const char* ToString(MissionOutcome outcome) {
  switch (outcome) {
    case MissionOutcome::kInProgress:
      return "in_progress";
    case MissionOutcome::kCompleted:
      return "completed";
    case MissionOutcome::kApproachTimeout:
      return "approach_timeout";
    case MissionOutcome::kAlignTimeout:
      return "align_timeout";
    case MissionOutcome::kRecoveryFailed:
      return "recovery_failed";
  }
  return "?";
}

}  // namespace tacsim::control
