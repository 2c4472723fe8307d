#pragma once
// Random valid scenarios from the declared operating envelope (scenario/envelope.h), for the soak
// test (ctest -L soak) and scripts/soak: wall yaw relative to the take-off heading, take-off
// heading jitter, path type and size, speed, friction and spring stiffness drawn uniformly (speed
// and stiffness log-uniformly), optionally a contact loss at a random mission phase. Draw i of a
// seed is always the same scenario, whatever the count.

#include <cstdint>
#include <string>

#include "scenario/scenario.h"

namespace tacsim {

enum class EnvelopeFault {
  kNone,         ///< nominal draws
  kContactLoss,  ///< one 1 s push-off in contact, alignment or following (a random phase)
};

/// Draw `index` of `seed`: a scenario named envelope-<fault>-<seed>-<index> with trials 1, its
/// duration from EstimateMissionDuration_s plus margin. Valid by construction (the draws stay
/// inside the envelope, and the path on the wall).
Scenario DrawEnvelopeScenario(uint64_t seed, int index, EnvelopeFault fault);

/// The drawn keys only (the rest keep their defaults), as a scenario file.
std::string EnvelopeScenarioYaml(const Scenario& drawn);

/// "none" / "contact_loss".
const char* ToString(EnvelopeFault fault);

}  // namespace tacsim
