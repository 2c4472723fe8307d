#include "scenario/scenario_overrides.h"

#include <cctype>
#include <optional>

#include "scenario/archive_traits.h"
#include "scenario/yaml_read_archive.h"

namespace tacsim {
namespace {

struct PathToken {
  bool is_index = false;
  std::string key;   // when !is_index
  size_t index = 0;  // when is_index
};

std::string Trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const size_t end = text.find_last_not_of(" \t");
  return text.substr(begin, end - begin + 1);
}

// "a.b[2].c" -> a, b, [2], c; nullopt when malformed
std::optional<std::vector<PathToken>> ParsePath(const std::string& path) {
  std::vector<PathToken> tokens;
  size_t i = 0;
  while (true) {
    // a key name
    const size_t name_end = path.find_first_of(".[]", i);
    const std::string name =
        path.substr(i, name_end == std::string::npos ? name_end : name_end - i);
    if (name.empty()) return std::nullopt;
    tokens.push_back(PathToken{false, name, 0});
    i = name_end;
    // any number of [index]
    while (i != std::string::npos && i < path.size() && path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) return std::nullopt;
      const std::string digits = path.substr(i + 1, close - i - 1);
      for (const char c : digits) {
        if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
      }
      // no list has a billion entries, and std::stoull would throw past 2^64
      if (digits.size() > 9) return std::nullopt;
      tokens.push_back(PathToken{true, "", static_cast<size_t>(std::stoull(digits))});
      i = close + 1;
    }
    if (i == std::string::npos || i == path.size()) return tokens;
    if (path[i] != '.') return std::nullopt;
    ++i;
  }
}

bool HasKey(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  }
  return false;
}

YAML::Node EmptyContainerFor(const PathToken& next) {
  return YAML::Node(next.is_index ? YAML::NodeType::Sequence : YAML::NodeType::Map);
}

class OverrideApplier {
 public:
  OverrideApplier(const std::string& text, KeyLocations* origins, std::vector<Diagnostic>* errors)
      : origin_{"--set " + text, 0, 0}, origins_(origins), errors_(errors) {}

  void Apply(const std::vector<PathToken>& tokens, const YAML::Node& value, YAML::Node* root) {
    if (!root->IsDefined() || root->IsNull()) *root = YAML::Node(YAML::NodeType::Map);
    // `current` aliases a node of the tree: reset() moves it, assignment writes into the tree
    YAML::Node current;
    current.reset(*root);
    std::string path;
    for (size_t k = 0; k < tokens.size(); ++k) {
      const PathToken& token = tokens[k];
      const bool last = k + 1 == tokens.size();
      const std::string child_path = token.is_index ? internal::IndexKeyPath(path, token.index)
                                                    : internal::JoinKeyPath(path, token.key);
      const YAML::Node child_value = last ? value : EmptyContainerFor(tokens[k + 1]);
      if (!token.is_index) {
        if (current.IsNull()) current = YAML::Node(YAML::NodeType::Map);
        if (!current.IsMap()) return NotA("a map", path, current);
        const bool exists = HasKey(current, token.key);
        if (last || !exists) {
          current[token.key] = child_value;
          origins_->Record(child_path, origin_);
        }
        if (!last) {
          YAML::Node next = current[token.key];
          current.reset(next);
        }
      } else {
        if (current.IsNull()) current = YAML::Node(YAML::NodeType::Sequence);
        if (!current.IsSequence()) return NotA("a list", path, current);
        const size_t size = current.size();
        if (token.index > size) {
          return Fail(path, "index " + std::to_string(token.index) + " is out of range: '" + path +
                                "' has " + std::to_string(size) + " entries (index " +
                                std::to_string(size) + " appends one)");
        }
        if (token.index == size) {
          current.push_back(child_value);
          origins_->Record(child_path, origin_);
        } else if (last) {
          current[token.index] = child_value;
          origins_->Record(child_path, origin_);
        }
        if (!last) {
          YAML::Node next = current[token.index];
          current.reset(next);
        }
      }
      path = child_path;
    }
  }

  void Fail(const std::string& key_path, std::string message) {
    errors_->push_back(Diagnostic{origin_, key_path, std::move(message)});
  }

 private:
  void NotA(const char* what, const std::string& path, const YAML::Node& node) {
    const std::string where = path.empty() ? "the document" : "'" + path + "'";
    Fail(path, "cannot set a key inside " + where + ": it is " + YamlReadArchive::Describe(node) +
                   ", not " + what);
  }

  SourceLocation origin_;
  KeyLocations* origins_;
  std::vector<Diagnostic>* errors_;
};

}  // namespace

void ApplyOverrides(const std::vector<std::string>& overrides, YAML::Node* root,
                    KeyLocations* origins, std::vector<Diagnostic>* errors) {
  for (const std::string& text : overrides) {
    OverrideApplier applier(text, origins, errors);
    const size_t equals = text.find('=');
    if (equals == std::string::npos) {
      applier.Fail("", "expected --set key.path=value");
      continue;
    }
    const std::string path = Trim(text.substr(0, equals));
    const std::optional<std::vector<PathToken>> tokens = ParsePath(path);
    if (!tokens) {
      applier.Fail("", "invalid key path '" + path +
                           "' (expected keys joined by '.', with [i] for "
                           "list entries, e.g. faults[0].severity)");
      continue;
    }
    YAML::Node value;
    try {
      value = YAML::Load(text.substr(equals + 1));
    } catch (const YAML::Exception& e) {
      applier.Fail(path, "malformed YAML value: " + YamlErrorText(e));
      continue;
    }
    applier.Apply(*tokens, value, root);
  }
}

}  // namespace tacsim
