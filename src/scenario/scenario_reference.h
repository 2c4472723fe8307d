#pragma once
// The scenario key reference (README, `tacsim` docs), generated from the Serialize lists so it
// can never fall out of date.

#include <string>
#include <vector>

namespace tacsim {

/// One documented key of the scenario file.
struct ScenarioKeyDoc {
  std::string key_path;  ///< e.g. `sensors.trackball.rate_hz`, `faults[].type`
  std::string type;      ///< "number", "integer", "bool", "string", "3 numbers", "section", ...
  std::string default_value;  ///< YAML text of the default ("" for sections)
  std::string doc;            ///< the Serialize doc string
};

/// Every key of a scenario in Serialize order, with its type, default and doc string. List
/// entries appear as `faults[].key`, map entries as `expect.<name>.key`.
std::vector<ScenarioKeyDoc> ScenarioKeyDocs();

/// ScenarioKeyDocs as a markdown table (| Key | Type | Default | Description |).
std::string ScenarioReference();

}  // namespace tacsim
