#include "scenario/scenario_io.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "metrics/expect_check.h"
#include "scenario/hardware_mirror.h"
#include "scenario/scenario_overrides.h"
#include "scenario/yaml_file_reader.h"
#include "scenario/yaml_read_archive.h"
#include "scenario/yaml_write_archive.h"

namespace tacsim {
namespace {

[[noreturn]] void ThrowOne(const std::string& file, const std::string& message) {
  throw ScenarioError({Diagnostic{SourceLocation{file, 0, 0}, "", message}});
}

// whether `path` is `ancestor` or a key inside it ("a.b" and "a.b[0]" are inside "a")
bool IsSameOrInside(const std::string& path, const std::string& ancestor) {
  if (path.compare(0, ancestor.size(), ancestor) != 0) return false;
  return path.size() == ancestor.size() || path[ancestor.size()] == '.' ||
         path[ancestor.size()] == '[';
}

// `expect: {mission_outcome: NAME}` is short for `mission_outcome: {equals: NAME}`; the scalar
// node moves into the map and keeps its position for error messages
void ExpandOutcomeShorthand(YAML::Node* root) {
  if (!root->IsMap() || !(*root)["expect"] || !(*root)["expect"].IsMap()) return;
  YAML::Node expect = (*root)["expect"];
  YAML::Node outcome = expect[metrics::kMissionOutcomeMetric];
  if (!outcome || !outcome.IsScalar()) return;
  YAML::Node band(YAML::NodeType::Map);
  band["equals"] = outcome;
  expect[metrics::kMissionOutcomeMetric] = band;
}

}  // namespace

Scenario LoadScenarioString(const std::string& yaml, const std::string& name_for_errors,
                            const std::vector<std::string>& overrides, KeyLocations* locations,
                            std::vector<Diagnostic>* warnings) {
  const std::string& file = name_for_errors;
  YAML::Node root = ParseYamlDocument(yaml, file);
  ExpandOutcomeShorthand(&root);
  std::vector<Diagnostic> errors;

  KeyLocations override_origins("--set");
  ApplyOverrides(overrides, &root, &override_origins, &errors);
  ExpandOutcomeShorthand(&root);  // --set expect.mission_outcome=NAME too

  KeyLocations found(file);
  YamlReadContext context(file, &override_origins, &found, &errors);
  // the document itself, where a missing required key is reported
  SourceLocation document = context.MarkLocation(root.Mark());
  if (!document.has_position()) document = SourceLocation{file, 1, 1};
  found.Record("", document);

  Scenario scenario;
  const bool is_map = !root.IsDefined() || root.IsNull() || root.IsMap();
  ReadYamlDocument(root, &context, &scenario);
  std::vector<Diagnostic> mirror_warnings = MirrorHardwareConstants(&scenario, found);

  if (is_map) {
    if (found.Find("name") == nullptr) {
      errors.push_back(Diagnostic{document, "name", "missing required key 'name'"});
    }
    // semantic problems, except of keys whose reading failed (they kept their defaults): the
    // same key, one inside it or one it is inside
    std::vector<std::string> failed_keys;
    for (const Diagnostic& d : errors) {
      if (!d.key_path.empty()) failed_keys.push_back(d.key_path);
    }
    for (Diagnostic& d : ValidateScenario(scenario, found)) {
      const bool echo =
          std::any_of(failed_keys.begin(), failed_keys.end(), [&d](const std::string& failed) {
            return IsSameOrInside(d.key_path, failed) || IsSameOrInside(failed, d.key_path);
          });
      if (!echo) errors.push_back(std::move(d));
    }
  }

  if (!errors.empty()) {
    SortDiagnostics(&errors);
    throw ScenarioError(std::move(errors));
  }
  if (warnings != nullptr) {
    *warnings = std::move(mirror_warnings);
  } else {
    for (const Diagnostic& w : mirror_warnings) std::cerr << w.ToString() << "\n";
  }
  if (locations != nullptr) *locations = std::move(found);
  return scenario;
}

Scenario LoadScenarioFile(const std::string& path, const std::vector<std::string>& overrides,
                          KeyLocations* locations, std::vector<Diagnostic>* warnings) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) {
    ThrowOne(path, "is a directory, not a scenario file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowOne(path, std::string("cannot open scenario file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) ThrowOne(path, std::string("cannot read scenario file: ") + std::strerror(errno));
  return LoadScenarioString(text.str(), path, overrides, locations, warnings);
}

std::string ScenarioToYaml(const Scenario& scenario) {
  return "# tacsim scenario, fully resolved: every key is written out, defaults included\n" +
         WriteYamlDocument(scenario);
}

void SaveScenario(const Scenario& scenario, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error("cannot write scenario file '" + path + "': " + std::strerror(errno));
  }
  out << ScenarioToYaml(scenario);
  out.flush();
  if (!out) {
    throw std::runtime_error("cannot write scenario file '" + path + "': " + std::strerror(errno));
  }
}

}  // namespace tacsim
