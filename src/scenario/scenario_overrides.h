#pragma once
// `--set key.path=value` overrides, applied to a scenario's YAML tree before it is read, so an
// override goes through exactly the same checks (types, unknown keys, semantics) as the file.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scenario/diagnostics.h"

namespace tacsim {

/// Applies each `key.path=value` of `overrides` in order to `*root`. The value is parsed as YAML
/// (`wall.position_m=[0,2.5]`, `faults[0].severity=0.3`, `faults[1]={type: slip}`); the path
/// uses `.` between keys and `[i]` for list entries (`i` equal to the list's size appends one).
/// Maps and lists missing on the way are created. Records in `*origins`, for the key path each
/// override sets and for every entry it creates, the location "--set key.path=value", so later
/// problems (unknown keys, wrong types, semantic checks) are attributed to the override.
/// Problems of the override itself (no `=`, bad path, malformed value, a path through a scalar,
/// an index past the end of a list) are appended to `*errors`.
void ApplyOverrides(const std::vector<std::string>& overrides, YAML::Node* root,
                    KeyLocations* origins, std::vector<Diagnostic>* errors);

}  // namespace tacsim
