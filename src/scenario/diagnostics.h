#pragma once
// Scenario diagnostics: where a key came from (file:line:col, or a `--set` override) and the
// collected error messages, thrown together as one ScenarioError.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace tacsim {

/// Where a value of a scenario came from. `line` and `column` are 1-based; line 0 means "no
/// position" (a default, a whole file, or a `--set` override whose text is in `file`).
struct SourceLocation {
  std::string file;  ///< file name as given by the user, or "--set key.path=value"
  int line = 0;      ///< 1-based line, 0 = unknown
  int column = 0;    ///< 1-based column, 0 = unknown

  bool has_position() const { return line > 0; }
  /// "file:line:col" or "file".
  std::string ToString() const;
};

/// One problem of a scenario, attributed to a key path such as `sensors.trackball.rate_hz` or
/// `faults[1].type` (empty for problems of the file as a whole, e.g. malformed YAML).
struct Diagnostic {
  SourceLocation where;
  std::string key_path;
  std::string message;

  /// "file:line:col: key.path: message" (the position and the key path are left out when empty).
  std::string ToString() const;
};

/// The source location of every key path read from a scenario (file and `--set` overrides).
class KeyLocations {
 public:
  /// `file` names the scenario for keys that have no recorded location.
  explicit KeyLocations(std::string file = "<scenario>") : file_(std::move(file)) {}

  /// The scenario's file name (as given to the loader).
  const std::string& file() const { return file_; }

  /// Records (or replaces) the location of `key_path`.
  void Record(const std::string& key_path, SourceLocation where);

  /// The location recorded for `key_path`, or nullptr when the key was not read from the file.
  const SourceLocation* Find(const std::string& key_path) const;

  /// The location of `key_path` or of its closest recorded ancestor (`faults[1]` for
  /// `faults[1].severity`), or nullptr.
  const SourceLocation* FindWithAncestors(const std::string& key_path) const;

  /// Where to report a problem of `key_path`: its recorded location, else the bare file name.
  SourceLocation LocationOf(const std::string& key_path) const;

  /// Every recorded key path, sorted ("" is the document itself, after a load).
  const std::map<std::string, SourceLocation>& all() const { return locations_; }

 private:
  std::string file_;
  std::map<std::string, SourceLocation> locations_;
};

/// A scenario that cannot be used: the complete list of problems found (reading, overrides and
/// semantic checks), one per line of what(), sorted by position in the file.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<Diagnostic> diagnostics);

  /// The problems, each with its own location (for editors, CI annotations, tests).
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// The parent of a key path: `faults[1]` for `faults[1].type`, `faults` for `faults[1]`, "" for
/// a top-level key.
std::string ParentKeyPath(const std::string& key_path);

/// Sorts diagnostics for display: file positions in order, then `--set` overrides, then
/// problems without a position (stable within each group).
void SortDiagnostics(std::vector<Diagnostic>* diagnostics);

}  // namespace tacsim
