#pragma once
// The one rulebook of the fault schedule (`faults:` in a scenario): the scenario validation
// reports every broken rule at its file position, FaultInjector refuses the first.

#include <vector>

#include "core/param_rules.h"
#include "faults/fault_spec.h"

namespace tacsim::faults {

/// At most this many faults: one LogRow::fault_flags bit each.
inline constexpr int kMaxFaults = 32;

/// One fault's rules (keys relative to its entry: "type", "start_s", ...).
void CheckRules(const FaultSpec& fault, RuleCheck* rules);
/// The schedule's: their count, and each fault's under "[i]." (the check's prefix "faults").
void CheckRules(const std::vector<FaultSpec>& faults, RuleCheck* rules);

}  // namespace tacsim::faults
