#include "scenario/diagnostics.h"

#include <algorithm>
#include <tuple>
#include <utility>

namespace tacsim {
namespace {

std::string JoinLines(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) {
    if (!text.empty()) text += '\n';
    text += d.ToString();
  }
  return text.empty() ? std::string("invalid scenario") : text;
}

bool IsOverride(const SourceLocation& where) { return where.file.rfind("--set ", 0) == 0; }

}  // namespace

std::string SourceLocation::ToString() const {
  if (!has_position()) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string Diagnostic::ToString() const {
  std::string text = where.ToString();
  text += ": ";
  if (!key_path.empty()) text += key_path + ": ";
  return text + message;
}

void KeyLocations::Record(const std::string& key_path, SourceLocation where) {
  locations_[key_path] = std::move(where);
}

const SourceLocation* KeyLocations::Find(const std::string& key_path) const {
  const auto it = locations_.find(key_path);
  return it == locations_.end() ? nullptr : &it->second;
}

const SourceLocation* KeyLocations::FindWithAncestors(const std::string& key_path) const {
  for (std::string path = key_path; !path.empty(); path = ParentKeyPath(path)) {
    if (const SourceLocation* where = Find(path)) return where;
  }
  return nullptr;
}

SourceLocation KeyLocations::LocationOf(const std::string& key_path) const {
  if (const SourceLocation* where = Find(key_path)) return *where;
  return SourceLocation{file_, 0, 0};
}

ScenarioError::ScenarioError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(JoinLines(diagnostics)), diagnostics_(std::move(diagnostics)) {}

std::string ParentKeyPath(const std::string& key_path) {
  if (!key_path.empty() && key_path.back() == ']') {
    const size_t open = key_path.rfind('[');
    return open == std::string::npos ? std::string() : key_path.substr(0, open);
  }
  const size_t dot = key_path.rfind('.');
  return dot == std::string::npos ? std::string() : key_path.substr(0, dot);
}

void SortDiagnostics(std::vector<Diagnostic>* diagnostics) {
  // group 0: positions in a file, 1: overrides, 2: no position
  const auto key = [](const Diagnostic& d) {
    const int group = d.where.has_position() ? 0 : (IsOverride(d.where) ? 1 : 2);
    return std::make_tuple(group, d.where.has_position() ? d.where.file : std::string(),
                           d.where.line, d.where.column);
  };
  std::stable_sort(diagnostics->begin(), diagnostics->end(),
                   [&key](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
}

}  // namespace tacsim
