#include "scenario/yaml_file_reader.h"

#include "scenario/yaml_read_archive.h"

namespace tacsim {

YAML::Node ParseYamlDocument(const std::string& yaml, const std::string& file) {
  try {
    return YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    // yaml-cpp marks are 0-based, -1 when unknown
    SourceLocation where{file, 0, 0};
    if (e.mark.line >= 0 && e.mark.column >= 0) where = {file, e.mark.line + 1, e.mark.column + 1};
    throw ScenarioError({Diagnostic{where, "", "malformed YAML: " + YamlErrorText(e)}});
  }
}

SourceLocation YamlFileReader::Where(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0 || mark.column < 0) return SourceLocation{file_, 0, 0};
  return SourceLocation{file_, mark.line + 1, mark.column + 1};
}

void YamlFileReader::Error(const YAML::Node& node, const std::string& key, std::string message) {
  errors_.push_back(Diagnostic{Where(node), key, std::move(message)});
}

void YamlFileReader::Throw() {
  SortDiagnostics(&errors_);
  throw ScenarioError(errors_);
}

}  // namespace tacsim
