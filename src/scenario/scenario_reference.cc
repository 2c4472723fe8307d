#include "scenario/scenario_reference.h"

#include <array>
#include <cstdint>
#include <map>
#include <optional>

#include "scenario/archive_traits.h"
#include "scenario/scenario.h"
#include "scenario/scenario_keys.h"
#include "scenario/yaml_format.h"

namespace tacsim {
namespace {

// An Archive for Serialize that lists keys with their defaults (descending into a default
// element for lists and maps, so their fields are documented too).
class ReferenceArchive {
 public:
  ReferenceArchive(std::string prefix, std::vector<ScenarioKeyDoc>* rows)
      : prefix_(std::move(prefix)), rows_(rows) {}

  template <typename T>
  void Visit(const char* key, T* field, const char* doc) {
    Describe(internal::JoinKeyPath(prefix_, key), *field, doc, rows_);
  }

  template <typename T>
  static void Fields(const std::string& prefix, const T& value, std::vector<ScenarioKeyDoc>* rows) {
    static_assert(internal::IsSerializable<T, ReferenceArchive>::value,
                  TACSIM_UNSUPPORTED_FIELD_MESSAGE);
    T copy = value;
    ReferenceArchive archive(prefix, rows);
    copy.Serialize(&archive);
  }

 private:
  using Rows = std::vector<ScenarioKeyDoc>;

  static void Describe(const std::string& path, bool value, const char* doc, Rows* rows) {
    rows->push_back({path, "bool", value ? "true" : "false", doc});
  }
  static void Describe(const std::string& path, int value, const char* doc, Rows* rows) {
    rows->push_back({path, "integer", std::to_string(value), doc});
  }
  static void Describe(const std::string& path, int64_t value, const char* doc, Rows* rows) {
    rows->push_back({path, "integer", std::to_string(value), doc});
  }
  static void Describe(const std::string& path, double value, const char* doc, Rows* rows) {
    rows->push_back({path, "number", FormatDouble(value), doc});
  }
  static void Describe(const std::string& path, const std::string& value, const char* doc,
                       Rows* rows) {
    rows->push_back(
        {path, "string", IsRequiredKey(path) ? "(required)" : FormatString(value), doc});
  }
  static void Describe(const std::string& path, const std::optional<double>& value, const char* doc,
                       Rows* rows) {
    rows->push_back({path, "number or null", FormatOptional(value), doc});
  }
  template <size_t N>
  static void Describe(const std::string& path, const std::array<double, N>& value, const char* doc,
                       Rows* rows) {
    rows->push_back({path, std::to_string(N) + " numbers", FormatArray(value), doc});
  }
  template <typename T>
  static void Describe(const std::string& path, const std::vector<T>& value, const char* doc,
                       Rows* rows) {
    rows->push_back({path, "list",
                     value.empty() ? "[]" : "(" + std::to_string(value.size()) + " entries)", doc});
    Fields(path + "[]", T{}, rows);
  }
  template <typename T>
  static void Describe(const std::string& path, const std::map<std::string, T>& value,
                       const char* doc, Rows* rows) {
    rows->push_back({path, "map",
                     value.empty() ? "{}" : "(" + std::to_string(value.size()) + " entries)", doc});
    Fields(path + ".<name>", T{}, rows);
  }
  template <typename T>
  static void Describe(const std::string& path, const T& value, const char* doc, Rows* rows) {
    rows->push_back({path, "section", "", doc});
    Fields(path, value, rows);
  }

  std::string prefix_;
  Rows* rows_;
};

// markdown table cells: pipes would end the cell
std::string Cell(const std::string& text, bool code) {
  std::string escaped;
  for (const char c : text) {
    if (c == '|') escaped += '\\';
    escaped += c == '\n' ? ' ' : c;
  }
  if (!code || escaped.empty()) return escaped;
  return "`" + escaped + "`";
}

}  // namespace

std::vector<ScenarioKeyDoc> ScenarioKeyDocs() {
  std::vector<ScenarioKeyDoc> rows;
  ReferenceArchive::Fields("", Scenario{}, &rows);
  return rows;
}

std::string ScenarioReference() {
  std::string text =
      "| Key | Type | Default | Description |\n"
      "|---|---|---|---|\n";
  for (const ScenarioKeyDoc& row : ScenarioKeyDocs()) {
    const bool is_placeholder = !row.default_value.empty() && row.default_value.front() == '(';
    text += "| " + Cell(row.key_path, true) + " | " + Cell(row.type, false) + " | " +
            Cell(row.default_value, !row.default_value.empty() && !is_placeholder) + " | " +
            Cell(row.doc, false) + " |\n";
  }
  return text;
}

}  // namespace tacsim
