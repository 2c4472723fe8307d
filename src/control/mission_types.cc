#include "control/mission_types.h"

namespace tacsim::control {

const char* ToString(MissionState state) { return NameOf(kMissionStates, state); }

const char* ToString(MissionEventType type) { return NameOf(kMissionEventTypes, type); }

const char* ToString(MissionOutcome outcome) { return NameOf(kMissionOutcomes, outcome); }

}  // namespace tacsim::control
