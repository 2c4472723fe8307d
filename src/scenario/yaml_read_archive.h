#pragma once
// YamlReadArchive: reads a YAML::Node tree into structs that list their fields in
// `template <typename A> void Serialize(A* a)` (src/core/serialize.h). Keys missing from the YAML
// keep the struct's defaults; every key read has its file:line:col recorded; every problem
// (wrong type, wrong length, unknown key, duplicate key) is collected, none is thrown.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenario/archive_traits.h"
#include "scenario/diagnostics.h"

namespace tacsim {

/// The state shared by all archives of one read: the file name, the `--set` overrides that
/// replaced parts of the tree, the key locations found and the problems found.
class YamlReadContext {
 public:
  /// `override_origins` maps the key paths set (or created) by `--set` to the override text; it
  /// may be null. `locations` and `errors` receive the results and must outlive the context.
  YamlReadContext(std::string file, const KeyLocations* override_origins, KeyLocations* locations,
                  std::vector<Diagnostic>* errors);

  const std::string& file() const { return file_; }

  /// Records where `key_path` was read: the override that set it, else the value's position (the
  /// key's position for an empty value). `key_node` is null for list elements.
  void RecordLocation(const std::string& key_path, const YAML::Node& value,
                      const YAML::Node* key_node);

  /// Where `key_path` (or its closest recorded ancestor) came from.
  SourceLocation LocationOf(const std::string& key_path) const;

  /// Where a key node of `key_path` sits (for unknown and duplicate keys).
  SourceLocation KeyLocation(const std::string& key_path, const YAML::Node& key_node) const;

  /// Reports a problem of `key_path` at its recorded location.
  void Error(const std::string& key_path, std::string message);

  /// Reports a problem of `key_path` at `where`.
  void ErrorAt(SourceLocation where, const std::string& key_path, std::string message);

  /// Position of a yaml-cpp mark (0-based) as a 1-based location in this file.
  SourceLocation MarkLocation(const YAML::Mark& mark) const;

  /// Number of problems reported so far.
  size_t error_count() const { return errors_->size(); }

 private:
  const SourceLocation* OverrideOrigin(const std::string& key_path) const;

  std::string file_;
  const KeyLocations* override_origins_;
  KeyLocations* locations_;
  std::vector<Diagnostic>* errors_;
};

/// An Archive for Serialize that reads one YAML map into a struct.
class YamlReadArchive {
 public:
  /// `map` must be a YAML map; `key_path` is the path of the struct ("" at the top level).
  YamlReadArchive(const YAML::Node& map, std::string key_path, YamlReadContext* context);

  /// Reads `key` into `*field` when the map has it; keeps the default otherwise.
  template <typename T>
  void Visit(const char* key, T* field, const char* /* doc */) {
    known_keys_.emplace_back(key);
    const Entry* entry = Take(key);
    if (entry == nullptr) return;
    const std::string path = internal::JoinKeyPath(key_path_, key);
    context_->RecordLocation(path, entry->value, &entry->key_node);
    Read(entry->value, path, context_, field);
  }

  /// Reports every key of the map that no Visit asked for (with a "did you mean" suggestion).
  void CheckUnknownKeys();

  /// Reads a struct (a YAML map; an empty value keeps every default).
  template <typename T>
  static void ReadStruct(const YAML::Node& node, const std::string& key_path,
                         YamlReadContext* context, T* value) {
    static_assert(internal::IsSerializable<T, YamlReadArchive>::value,
                  TACSIM_UNSUPPORTED_FIELD_MESSAGE);
    if (node.IsNull()) return;
    if (!node.IsMap()) {
      context->Error(key_path, "expected a map of keys, got " + Describe(node));
      return;
    }
    YamlReadArchive archive(node, key_path, context);
    value->Serialize(&archive);
    archive.CheckUnknownKeys();
  }

  /// "'text'", "a sequence", "a map" or "an empty value" (for messages).
  static std::string Describe(const YAML::Node& node);

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node;
    YAML::Node value;
    bool visited = false;
  };

  // the entry of `key`, marked visited, or nullptr
  const Entry* Take(const std::string& key);

  static void Read(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                   bool* value);
  static void Read(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                   int* value);
  static void Read(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                   int64_t* value);
  static void Read(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                   double* value);
  static void Read(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                   std::string* value);
  static void Read(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                   std::optional<double>* value);

  // an element of a sequence or a map at `path` (key_node: its key in a map): where it stands
  // in the file is recorded, then it is read
  template <typename T>
  static void ReadElement(const YAML::Node& node, const std::string& path,
                          const YAML::Node* key_node, YamlReadContext* context, T* value) {
    context->RecordLocation(path, node, key_node);
    Read(node, path, context, value);
  }

  // the start of a list or map value: true when `node` holds elements to read into the (cleared)
  // container; null is an empty one, another kind than `right_kind` an error that keeps it
  template <typename Container>
  static bool StartContainer(const YAML::Node& node, bool right_kind, const char* expected,
                             const std::string& path, YamlReadContext* context, Container* value) {
    if (!node.IsNull() && !right_kind) {
      context->Error(path, std::string("expected ") + expected + ", got " + Describe(node));
      return false;
    }
    value->clear();
    return !node.IsNull();
  }

  template <size_t N>
  static void Read(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                   std::array<double, N>* value) {
    if (!node.IsSequence() || node.size() != N) {
      const std::string got =
          node.IsSequence() ? std::to_string(node.size()) + " elements" : Describe(node);
      context->Error(path, "expected a sequence of " + std::to_string(N) + " numbers, got " + got);
      return;
    }
    for (size_t i = 0; i < N; ++i) {
      ReadElement(node[i], internal::IndexKeyPath(path, i), nullptr, context, &(*value)[i]);
    }
  }

  template <typename T>
  static void Read(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                   std::vector<T>* value) {
    if (!StartContainer(node, node.IsSequence(), "a list", path, context, value)) return;
    for (size_t i = 0; i < node.size(); ++i) {
      T element{};
      ReadElement(node[i], internal::IndexKeyPath(path, i), nullptr, context, &element);
      value->push_back(std::move(element));
    }
  }

  template <typename T>
  static void Read(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                   std::map<std::string, T>* value) {
    if (!StartContainer(node, node.IsMap(), "a map", path, context, value)) return;
    for (const auto& [key, entry_node, key_node] : MapEntries(node, path, context)) {
      T element{};
      ReadElement(entry_node, internal::JoinKeyPath(path, key), &key_node, context, &element);
      (*value)[key] = std::move(element);
    }
  }

  template <typename T>
  static void Read(const YAML::Node& node, const std::string& path, YamlReadContext* context,
                   T* value) {
    ReadStruct(node, path, context, value);
  }

  struct MapEntry {
    std::string key;
    YAML::Node value;
    YAML::Node key_node;
  };
  // the entries of a map in file order; reports non-scalar and duplicate keys (and skips them)
  static std::vector<MapEntry> MapEntries(const YAML::Node& map, const std::string& path,
                                          YamlReadContext* context);

  std::string key_path_;
  YamlReadContext* context_;
  std::vector<Entry> entries_;
  std::vector<std::string> known_keys_;  // every key Visit asked for, in Serialize order
};

/// The explanation of a yaml-cpp parse error: its own message, except for yaml-cpp's guard
/// against deep nesting (which protects the stack but only says "bad file").
std::string YamlErrorText(const YAML::Exception& error);

/// Reads a whole document into `*value`: `root` must be a map (or empty: all defaults).
template <typename T>
void ReadYamlDocument(const YAML::Node& root, YamlReadContext* context, T* value) {
  if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
    context->ErrorAt(
        context->MarkLocation(root.Mark()), "",
        "expected a map of keys at the top level, got " + YamlReadArchive::Describe(root));
    return;
  }
  YamlReadArchive::ReadStruct(root, "", context, value);
}

}  // namespace tacsim
