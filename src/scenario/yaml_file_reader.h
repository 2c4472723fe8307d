#pragma once
// The part every reader of a YAML input file shares (sweep files, bag mapping files): each
// problem collected at its node's file:line:col, all thrown together as one ScenarioError, and
// the scenario reader's wording for an unknown key (UnknownKeyMessage).

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scenario/diagnostics.h"
#include "scenario/did_you_mean.h"

namespace tacsim {

/// The parsed document of a YAML input; malformed YAML throws a ScenarioError at its
/// file:line:col at once (nothing else can be checked).
YAML::Node ParseYamlDocument(const std::string& yaml, const std::string& file);

class YamlFileReader {
 protected:
  explicit YamlFileReader(std::string file) : file_(std::move(file)) {}

  SourceLocation Where(const YAML::Node& node) const;
  void Error(const YAML::Node& node, const std::string& key, std::string message);
  /// Throws every collected problem, sorted by position.
  [[noreturn]] void Throw();
  bool has_errors() const { return !errors_.empty(); }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<Diagnostic> errors_;
};

}  // namespace tacsim
