#pragma once
// Public API of src/scenario: YAML scenario files <-> Scenario, with `--set` overrides and every
// problem reported as `file:line:col: key.path: message` (docs/scenarios.md and
// "Command line"). The only part of tacsim that touches yaml-cpp; this header does not expose it.

#include <string>
#include <vector>

#include "scenario/diagnostics.h"
#include "scenario/scenario.h"
#include "scenario/scenario_reference.h"
#include "scenario/scenario_validate.h"

namespace tacsim {

/// Reads the scenario file at `path`, applies `overrides` (each `key.path=value`, the value parsed
/// as YAML, in order, before the file is read into the struct) and validates the result
/// (ValidateScenario). Keys the file does not give keep their defaults, except the estimator's
/// hardware constants, which follow the sensor's (MirrorHardwareConstants).
/// @param locations  when not null, receives where every key path came from.
/// @param warnings   when not null, receives the warnings (an explicit estimator constant that
///                   differs from the sensor's); when null, each is printed to stderr, one line.
/// @throws ScenarioError listing every problem found, one per line, each with its location: an
///         unreadable file, malformed YAML, wrong types and lengths, unknown keys (with a "did you
///         mean"), a missing `name`, bad overrides and semantic errors.
Scenario LoadScenarioFile(const std::string& path, const std::vector<std::string>& overrides = {},
                          KeyLocations* locations = nullptr,
                          std::vector<Diagnostic>* warnings = nullptr);

/// LoadScenarioFile on YAML text; `name_for_errors` is the file name used in the messages.
Scenario LoadScenarioString(const std::string& yaml, const std::string& name_for_errors,
                            const std::vector<std::string>& overrides = {},
                            KeyLocations* locations = nullptr,
                            std::vector<Diagnostic>* warnings = nullptr);

/// The fully resolved scenario as YAML: every key written out (defaults too), each key's doc
/// string as a trailing comment, numbers in their shortest exact form. Reading it back gives an
/// identical Scenario.
std::string ScenarioToYaml(const Scenario& scenario);

/// Writes ScenarioToYaml(scenario) to `path` (a run folder's scenario.yaml).
/// @throws std::runtime_error naming the path when it cannot be written.
void SaveScenario(const Scenario& scenario, const std::string& path);

}  // namespace tacsim
