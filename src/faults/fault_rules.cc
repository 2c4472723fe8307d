#include "faults/fault_rules.h"

#include <string>

#include "core/number_text.h"
#include "faults/fault_type.h"

namespace tacsim::faults {

void CheckRules(const FaultSpec& f, RuleCheck* r) {
  if (f.type.empty()) {  // shown at the fault's entry: the key is not in the file
    r->Require(false, "type", "missing fault type; valid values: " + JoinNames(kFaultTypes, ", "),
               {""});
  } else {
    r->OneOf("type", f.type, kFaultTypes);
  }
  r->OneOf("anchor", f.anchor, kFaultAnchors);
  r->OneOf("ball", f.ball, kFaultBalls);
  r->NonNegative("start_s", f.start_s);
  r->Require(!(f.end_s >= 0.0 && f.start_s >= 0.0 && !(f.end_s > f.start_s)), "end_s",
             "end_s " + FormatNumber(f.end_s) + " must be after start_s " +
                 FormatNumber(f.start_s) + " (or < 0 for the end of the run)",
             {"start_s", ""});
  r->InRange("probability", f.probability, 0.0, 1.0);
  r->InRange("severity", f.severity, 0.0, 1.0);
  r->Require(f.k_scale_error > -1.0, "k_scale_error",
             "must be > -1, got " + FormatNumber(f.k_scale_error));
  r->InRange("phi_bias_deg", f.phi_bias_deg, -90.0, 90.0);
  r->NonNegative("push_force_n", f.push_force_n);
}

void CheckRules(const std::vector<FaultSpec>& faults, RuleCheck* r) {
  for (size_t i = 0; i < faults.size(); ++i) {
    r->Nested("[" + std::to_string(i) + "].", faults[i]);
  }
  r->Require(
      faults.size() <= static_cast<size_t>(kMaxFaults), "",
      "at most " + std::to_string(kMaxFaults) + " faults, got " + std::to_string(faults.size()));
}

}  // namespace tacsim::faults
