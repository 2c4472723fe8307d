#pragma once
// A bag mapping file (`tacsim replay BAG --mapping FILE`, docs/rosbag.md "Mapping file"): per
// replay role its topic, units and conventions, over the authors' defaults. Read with yaml-cpp,
// every problem reported as `file:line:col: key: message` (ScenarioError), unknown keys with a
// did-you-mean, as for scenarios and sweeps.

#include <string>

#include "metrics/bag_mapping.h"
#include "scenario/diagnostics.h"

namespace tacsim {

/// Reads a mapping file. @throws ScenarioError naming file:line:col and key for every problem.
metrics::BagMapping LoadBagMappingFile(const std::string& path);

/// LoadBagMappingFile on YAML text; `file` names it in messages.
metrics::BagMapping LoadBagMappingString(const std::string& yaml, const std::string& file);

}  // namespace tacsim
