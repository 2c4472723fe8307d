#include "control/flight_control_rules.h"

namespace tacsim::control {

void CheckRules(const FlightControlParams& p, RuleCheck* r) {
  r->InOpenRange("max_tilt_deg", p.max_tilt_deg, 0.0, 90.0);
  r->Positive("mocap_timeout_s", p.mocap_timeout_s);
}

}  // namespace tacsim::control
