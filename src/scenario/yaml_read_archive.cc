#include "scenario/yaml_read_archive.h"

#include <yaml-cpp/depthguard.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "scenario/did_you_mean.h"

namespace tacsim {
namespace {

// YAML spellings of the non-finite floats, which a scenario never wants
bool IsYamlNonFinite(const std::string& text) {
  static const char* const kSpellings[] = {".inf",  ".Inf",  ".INF",  "+.inf", "+.Inf", "+.INF",
                                           "-.inf", "-.Inf", "-.INF", ".nan",  ".NaN",  ".NAN"};
  for (const char* spelling : kSpellings) {
    if (text == spelling) return true;
  }
  return false;
}

// strict, locale-independent decimal parsing of a whole scalar
bool ParseDouble(const std::string& text, double* value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end) return false;
  const auto result = std::from_chars(begin, end, *value, std::chars_format::general);
  return result.ec == std::errc() && result.ptr == end;
}

// 1 = parsed, 0 = not an integer, -1 = an integer out of int64 range
int ParseInt64(const std::string& text, int64_t* value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end) return 0;
  const auto result = std::from_chars(begin, end, *value, 10);
  if (result.ptr != end) return 0;
  if (result.ec == std::errc::result_out_of_range) return -1;
  return result.ec == std::errc() ? 1 : 0;
}

// reads an integer scalar in [min, max]; false after reporting the problem
bool ReadInteger(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                 int64_t min, int64_t max, int64_t* value) {
  if (!node.IsScalar()) {
    context->Error(path, "expected an integer, got " + YamlReadArchive::Describe(node));
    return false;
  }
  const int parsed = ParseInt64(node.Scalar(), value);
  if (parsed == 0) {
    context->Error(path, "expected an integer, got " + YamlReadArchive::Describe(node));
    return false;
  }
  if (parsed < 0 || *value < min || *value > max) {
    context->Error(path, "integer " + node.Scalar() + " is out of range [" + std::to_string(min) +
                             ", " + std::to_string(max) + "]");
    return false;
  }
  return true;
}

}  // namespace

std::string YamlErrorText(const YAML::Exception& error) {
  // measured with yaml-cpp 0.7.0: its parser counts several frames per level and stops at 2000
  if (dynamic_cast<const YAML::DeepRecursion*>(&error) != nullptr) {
    return "collections nested too deeply (yaml-cpp stops at about 500 levels; a scenario needs "
           "fewer than 10)";
  }
  return error.msg;
}

YamlReadContext::YamlReadContext(std::string file, const KeyLocations* override_origins,
                                 KeyLocations* locations, std::vector<Diagnostic>* errors)
    : file_(std::move(file)),
      override_origins_(override_origins),
      locations_(locations),
      errors_(errors) {}

const SourceLocation* YamlReadContext::OverrideOrigin(const std::string& key_path) const {
  return override_origins_ == nullptr ? nullptr : override_origins_->FindWithAncestors(key_path);
}

SourceLocation YamlReadContext::MarkLocation(const YAML::Mark& mark) const {
  // yaml-cpp marks are 0-based; a missing mark is -1
  if (mark.line < 0 || mark.column < 0) return SourceLocation{file_, 0, 0};
  return SourceLocation{file_, mark.line + 1, mark.column + 1};
}

void YamlReadContext::RecordLocation(const std::string& key_path, const YAML::Node& value,
                                     const YAML::Node* key_node) {
  if (const SourceLocation* origin = OverrideOrigin(key_path)) {
    locations_->Record(key_path, *origin);
    return;
  }
  // an empty value's mark points past the key (often at the next line): use the key instead
  SourceLocation where = MarkLocation(value.Mark());
  if (key_node != nullptr && (value.IsNull() || !where.has_position())) {
    where = MarkLocation(key_node->Mark());
  }
  locations_->Record(key_path, std::move(where));
}

SourceLocation YamlReadContext::LocationOf(const std::string& key_path) const {
  if (const SourceLocation* where = locations_->FindWithAncestors(key_path)) return *where;
  return SourceLocation{file_, 0, 0};
}

SourceLocation YamlReadContext::KeyLocation(const std::string& key_path,
                                            const YAML::Node& key_node) const {
  if (const SourceLocation* origin = OverrideOrigin(key_path)) return *origin;
  return MarkLocation(key_node.Mark());
}

void YamlReadContext::Error(const std::string& key_path, std::string message) {
  ErrorAt(LocationOf(key_path), key_path, std::move(message));
}

void YamlReadContext::ErrorAt(SourceLocation where, const std::string& key_path,
                              std::string message) {
  errors_->push_back(Diagnostic{std::move(where), key_path, std::move(message)});
}

YamlReadArchive::YamlReadArchive(const YAML::Node& map, std::string key_path,
                                 YamlReadContext* context)
    : key_path_(std::move(key_path)), context_(context) {
  for (MapEntry& entry : MapEntries(map, key_path_, context_)) {
    entries_.push_back(Entry{std::move(entry.key), entry.key_node, entry.value, false});
  }
}

std::vector<YamlReadArchive::MapEntry> YamlReadArchive::MapEntries(const YAML::Node& map,
                                                                   const std::string& path,
                                                                   YamlReadContext* context) {
  std::vector<MapEntry> entries;
  for (auto it = map.begin(); it != map.end(); ++it) {
    // copies: the iterator's pair is a temporary proxy
    const YAML::Node key_node = it->first;
    const YAML::Node value = it->second;
    if (!key_node.IsScalar()) {
      context->ErrorAt(context->MarkLocation(key_node.Mark()), path,
                       "keys must be plain names, got " + Describe(key_node));
      continue;
    }
    const std::string key = key_node.Scalar();
    const std::string key_path = internal::JoinKeyPath(path, key);
    bool duplicate = false;
    for (const MapEntry& earlier : entries) {
      if (earlier.key != key) continue;
      const SourceLocation first = context->KeyLocation(key_path, earlier.key_node);
      context->ErrorAt(
          context->KeyLocation(key_path, key_node), key_path,
          "duplicate key '" + key + "'" +
              (first.has_position() ? " (first given at line " + std::to_string(first.line) + ")"
                                    : std::string()));
      duplicate = true;
      break;
    }
    if (!duplicate) entries.push_back(MapEntry{key, value, key_node});
  }
  return entries;
}

const YamlReadArchive::Entry* YamlReadArchive::Take(const std::string& key) {
  for (Entry& entry : entries_) {
    if (entry.key == key) {
      entry.visited = true;
      return &entry;
    }
  }
  return nullptr;
}

void YamlReadArchive::CheckUnknownKeys() {
  for (const Entry& entry : entries_) {
    if (entry.visited) continue;
    const std::string path = internal::JoinKeyPath(key_path_, entry.key);
    context_->ErrorAt(context_->KeyLocation(path, entry.key_node), path,
                      UnknownKeyMessage(entry.key, known_keys_));
  }
}

std::string YamlReadArchive::Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "an empty value";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a map";
  return "'" + node.Scalar() + "'";
}

void YamlReadArchive::Read(const YAML::Node& node, const std::string& path,
                           YamlReadContext* context, bool* value) {
  bool parsed = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, parsed)) {
    context->Error(path, "expected true or false, got " + Describe(node));
    return;
  }
  *value = parsed;
}

void YamlReadArchive::Read(const YAML::Node& node, const std::string& path,
                           YamlReadContext* context, int* value) {
  int64_t parsed = 0;
  if (ReadInteger(node, path, context, std::numeric_limits<int>::min(),
                  std::numeric_limits<int>::max(), &parsed)) {
    *value = static_cast<int>(parsed);
  }
}

void YamlReadArchive::Read(const YAML::Node& node, const std::string& path,
                           YamlReadContext* context, int64_t* value) {
  int64_t parsed = 0;
  if (ReadInteger(node, path, context, std::numeric_limits<int64_t>::min(),
                  std::numeric_limits<int64_t>::max(), &parsed)) {
    *value = parsed;
  }
}

void YamlReadArchive::Read(const YAML::Node& node, const std::string& path,
                           YamlReadContext* context, double* value) {
  double parsed = 0.0;
  if (node.IsScalar() && IsYamlNonFinite(node.Scalar())) {
    context->Error(path, "expected a finite number, got " + Describe(node));
    return;
  }
  if (!node.IsScalar() || !ParseDouble(node.Scalar(), &parsed)) {
    context->Error(path, "expected a number, got " + Describe(node));
    return;
  }
  if (!std::isfinite(parsed)) {
    context->Error(path, "expected a finite number, got " + Describe(node));
    return;
  }
  *value = parsed;
}

void YamlReadArchive::Read(const YAML::Node& node, const std::string& path,
                           YamlReadContext* context, std::string* value) {
  if (!node.IsScalar()) {
    context->Error(path, "expected a string, got " + Describe(node));
    return;
  }
  *value = node.Scalar();
}

void YamlReadArchive::Read(const YAML::Node& node, const std::string& path,
                           YamlReadContext* context, std::optional<double>* value) {
  if (node.IsNull()) {
    value->reset();
    return;
  }
  double parsed = 0.0;
  const size_t errors_before = context->error_count();
  Read(node, path, context, &parsed);
  if (context->error_count() == errors_before) *value = parsed;
}

}  // namespace tacsim
