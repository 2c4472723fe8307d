#pragma once
// YamlWriteArchive: writes structs that list their fields in Serialize (src/core/serialize.h) as
// block YAML with every field written out (defaults included) and each field's doc string as a
// trailing comment. Numbers are written in their shortest exact form, so reading the text back
// gives bit-identical values.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenario/archive_traits.h"
#include "scenario/yaml_format.h"

namespace tacsim {

/// An Archive for Serialize that appends YAML lines for one struct.
class YamlWriteArchive {
 public:
  /// One output line: its text and the comment to append.
  struct Line {
    std::string text;
    std::string comment;
  };

  /// Appends lines at `indent` spaces to `*lines`.
  YamlWriteArchive(int indent, std::vector<Line>* lines) : indent_(indent), lines_(lines) {}

  template <typename T>
  void Visit(const char* key, T* field, const char* doc) {
    Write(indent_, FormatString(key), *field, doc, lines_);
  }

  /// Writes a struct's fields at `indent`.
  template <typename T>
  static void WriteFields(int indent, const T& value, std::vector<Line>* lines) {
    static_assert(internal::IsSerializable<T, YamlWriteArchive>::value,
                  TACSIM_UNSUPPORTED_FIELD_MESSAGE);
    // Serialize takes non-const pointers; it only reads them here
    T copy = value;
    YamlWriteArchive archive(indent, lines);
    copy.Serialize(&archive);
  }

  /// The lines as text, comments aligned.
  static std::string Join(const std::vector<Line>& lines);

 private:
  static void Scalar(int indent, const std::string& key, const std::string& value, const char* doc,
                     std::vector<Line>* lines) {
    lines->push_back(Line{std::string(indent, ' ') + key + ": " + value, doc});
  }

  static void Write(int indent, const std::string& key, bool value, const char* doc,
                    std::vector<Line>* lines) {
    Scalar(indent, key, value ? "true" : "false", doc, lines);
  }
  static void Write(int indent, const std::string& key, int value, const char* doc,
                    std::vector<Line>* lines) {
    Scalar(indent, key, std::to_string(value), doc, lines);
  }
  static void Write(int indent, const std::string& key, int64_t value, const char* doc,
                    std::vector<Line>* lines) {
    Scalar(indent, key, std::to_string(value), doc, lines);
  }
  static void Write(int indent, const std::string& key, double value, const char* doc,
                    std::vector<Line>* lines) {
    Scalar(indent, key, FormatDouble(value), doc, lines);
  }
  static void Write(int indent, const std::string& key, const std::string& value, const char* doc,
                    std::vector<Line>* lines) {
    Scalar(indent, key, FormatString(value), doc, lines);
  }
  static void Write(int indent, const std::string& key, const std::optional<double>& value,
                    const char* doc, std::vector<Line>* lines) {
    Scalar(indent, key, FormatOptional(value), doc, lines);
  }
  template <size_t N>
  static void Write(int indent, const std::string& key, const std::array<double, N>& value,
                    const char* doc, std::vector<Line>* lines) {
    Scalar(indent, key, FormatArray(value), doc, lines);
  }

  template <typename T>
  static void Write(int indent, const std::string& key, const std::vector<T>& value,
                    const char* doc, std::vector<Line>* lines) {
    if (value.empty()) return Scalar(indent, key, "[]", doc, lines);
    lines->push_back(Line{std::string(indent, ' ') + key + ":", doc});
    for (const T& element : value) {
      // the element's fields at indent + 4, the first one behind "- " at indent + 2
      const size_t first = lines->size();
      WriteFields(indent + 4, element, lines);
      if (lines->size() == first) {
        lines->push_back(Line{std::string(indent + 2, ' ') + "- {}", ""});
      } else {
        (*lines)[first].text.replace(indent + 2, 2, "- ");
      }
    }
  }

  template <typename T>
  static void Write(int indent, const std::string& key, const std::map<std::string, T>& value,
                    const char* doc, std::vector<Line>* lines) {
    if (value.empty()) return Scalar(indent, key, "{}", doc, lines);
    lines->push_back(Line{std::string(indent, ' ') + key + ":", doc});
    for (const auto& [name, element] : value) {
      Write(indent + 2, FormatString(name), element, "", lines);
    }
  }

  // a nested struct
  template <typename T>
  static void Write(int indent, const std::string& key, const T& value, const char* doc,
                    std::vector<Line>* lines) {
    const size_t header = lines->size();
    lines->push_back(Line{std::string(indent, ' ') + key + ":", doc});
    WriteFields(indent + 2, value, lines);
    if (lines->size() == header + 1) (*lines)[header].text += " {}";
  }

  int indent_;
  std::vector<Line>* lines_;
};

/// The YAML text of `value` (every field, docs as comments), without a trailing header.
template <typename T>
std::string WriteYamlDocument(const T& value) {
  std::vector<YamlWriteArchive::Line> lines;
  YamlWriteArchive::WriteFields(0, value, &lines);
  return YamlWriteArchive::Join(lines);
}

}  // namespace tacsim
