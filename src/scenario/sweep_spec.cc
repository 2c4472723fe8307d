#include "scenario/sweep_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "scenario/did_you_mean.h"
#include "scenario/yaml_file_reader.h"
#include "scenario/yaml_read_archive.h"

namespace tacsim {
namespace {
namespace fs = std::filesystem;

const std::vector<std::string> kTopKeys = {"name",   "base", "axes", "design",
                                           "trials", "seed", "set",  "metric"};
const std::vector<std::string> kDesignKeys = {"type", "samples", "seed"};
const std::vector<std::string> kRangeKeys = {"from", "to", "steps", "log"};

// collects the problems of one sweep file, each at its node's position
class SweepReader : YamlFileReader {
 public:
  SweepReader(std::string file, std::string base_dir)
      : YamlFileReader(std::move(file)), base_dir_(std::move(base_dir)) {}

  SweepSpec Read(const YAML::Node& root) {
    SweepSpec spec;
    spec.file = file();
    spec.name = fs::path(file()).stem().string();
    if (!root.IsMap()) {
      Error(root, "", "a sweep file is a map (base:, axes:, design:, trials:)");
      Throw();
    }
    std::set<std::string> seen;
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string key = it->first.as<std::string>("");
      if (!seen.insert(key).second) {
        Error(it->first, key, "given twice");
        continue;
      }
      if (std::find(kTopKeys.begin(), kTopKeys.end(), key) == kTopKeys.end()) {
        UnknownKey(it->first, key, kTopKeys);
      }
    }
    if (root["name"]) spec.name = Scalar(root["name"], "name");
    if (!root["base"]) {
      Error(root, "base", "missing: the scenario file or folder the sweep varies");
    } else {
      const std::string base = Scalar(root["base"], "base");
      spec.base_where = Where(root["base"]);
      spec.base = fs::path(base).is_absolute() ? base : (fs::path(base_dir_) / base).string();
      spec.base = fs::path(spec.base).lexically_normal().string();
      std::error_code error;
      if (!base.empty() && !fs::exists(spec.base, error)) {
        Error(root["base"], "base", "no such scenario file or folder: " + spec.base);
      }
    }
    if (root["trials"]) {
      spec.trials = Int(root["trials"], "trials");
      if (spec.trials < 1) Error(root["trials"], "trials", "must be at least 1");
    }
    if (root["seed"]) spec.seed = Int(root["seed"], "seed");
    if (root["metric"]) spec.metric = Scalar(root["metric"], "metric");
    if (root["set"]) ReadSet(root["set"], &spec);
    ReadDesign(root["design"], &spec);
    if (!root["axes"]) {
      Error(root, "axes", "missing: at least one `key.path: [values]` or `{from, to, steps}`");
    } else {
      ReadAxes(root["axes"], &spec);
    }
    if (has_errors()) Throw();
    return spec;
  }

 private:
  // the scenario reader's wording: a suggestion when one is close, else the valid keys
  void UnknownKey(const YAML::Node& node, const std::string& key,
                  const std::vector<std::string>& known) {
    const size_t dot = key.rfind('.');
    const std::string bare = dot == std::string::npos ? key : key.substr(dot + 1);
    Error(node, key, UnknownKeyMessage(bare, known));
  }

  std::string Scalar(const YAML::Node& node, const std::string& key) {
    if (!node.IsScalar()) {
      Error(node, key, "expected a scalar, got " + YamlReadArchive::Describe(node));
      return "";
    }
    return node.Scalar();
  }

  int64_t Int(const YAML::Node& node, const std::string& key) {
    try {
      if (node.IsScalar()) return node.as<int64_t>();
    } catch (const YAML::Exception&) {
    }
    Error(node, key, "expected an integer, got " + YamlReadArchive::Describe(node));
    return 0;
  }

  std::optional<double> Number(const YAML::Node& node, const std::string& key) {
    try {
      if (node.IsScalar()) {
        const double value = node.as<double>();
        if (std::isfinite(value)) return value;
      }
    } catch (const YAML::Exception&) {
    }
    Error(node, key, "expected a finite number, got " + YamlReadArchive::Describe(node));
    return std::nullopt;
  }

  // `set: {key.path: value, ...}`: overrides of every run
  void ReadSet(const YAML::Node node, SweepSpec* spec) {
    if (!node.IsMap()) {
      Error(node, "set",
            "expected a map of key.path: value, got " + YamlReadArchive::Describe(node));
      return;
    }
    for (auto it = node.begin(); it != node.end(); ++it) {
      spec->overrides.push_back(it->first.as<std::string>("") + "=" + FlowText(it->second));
    }
  }

  void ReadDesign(const YAML::Node node, SweepSpec* spec) {
    if (!node) return;             // grid
    const YAML::Node& map = node;  // const access: operator[] must not add keys
    if (map.IsMap()) {
      for (auto it = map.begin(); it != map.end(); ++it) {
        const std::string key = it->first.as<std::string>("");
        if (std::find(kDesignKeys.begin(), kDesignKeys.end(), key) == kDesignKeys.end()) {
          UnknownKey(it->first, "design." + key, kDesignKeys);
        }
      }
      if (!map["type"]) {
        Error(map, "design.type", "missing: " + JoinNamesOr(kSweepDesigns));
        return;
      }
      if (map["samples"]) spec->samples = static_cast<int>(Int(map["samples"], "design.samples"));
      if (map["seed"]) spec->design_seed = static_cast<uint64_t>(Int(map["seed"], "design.seed"));
    }
    const YAML::Node type = map.IsMap() ? map["type"] : map;
    const std::string name = Scalar(type, "design");
    const std::optional<SweepDesign> design = ValueOf(kSweepDesigns, name);
    if (!design) {
      Error(type, "design", "unknown design '" + name + "': " + JoinNamesOr(kSweepDesigns));
      return;
    }
    spec->design = *design;
    if (spec->design != SweepDesign::kGrid && spec->samples < 1) {
      Error(node, "design.samples",
            std::string(SweepDesignName(spec->design)) + " needs samples: design: {type: " + name +
                ", samples: N, seed: S}");
    }
  }

  void ReadAxes(const YAML::Node node, SweepSpec* spec) {
    if (!node.IsMap() || node.size() == 0) {
      Error(node, "axes",
            "expected a map of key.path: [values] or {from, to, steps}, got " +
                YamlReadArchive::Describe(node));
      return;
    }
    std::set<std::string> keys;
    for (auto it = node.begin(); it != node.end(); ++it) {
      SweepAxis axis;
      axis.key = it->first.as<std::string>("");
      axis.where = Where(it->first);
      const std::string label = "axes." + axis.key;
      if (!keys.insert(axis.key).second) {
        Error(it->first, label, "axis given twice");
        continue;
      }
      const YAML::Node value = it->second;
      if (value.IsSequence()) {
        if (value.size() == 0) Error(value, label, "an axis needs at least one value");
        for (const YAML::Node& v : value) {
          axis.values.push_back(FlowText(v));
          axis.value_locations.push_back(Where(v));
        }
      } else if (value.IsMap()) {
        ReadRange(value, label, spec->design, &axis);
      } else {
        Error(value, label,
              "expected a list of values or {from, to, steps} / {from, to, log: true}, got " +
                  YamlReadArchive::Describe(value));
      }
      spec->axes.push_back(std::move(axis));
    }
  }

  void ReadRange(const YAML::Node node, const std::string& label, SweepDesign design,
                 SweepAxis* axis) {
    axis->is_range = true;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.as<std::string>("");
      if (std::find(kRangeKeys.begin(), kRangeKeys.end(), key) == kRangeKeys.end()) {
        UnknownKey(it->first, label + "." + key, kRangeKeys);
      }
    }
    const std::optional<double> from =
        node["from"] ? Number(node["from"], label + ".from") : std::nullopt;
    const std::optional<double> to = node["to"] ? Number(node["to"], label + ".to") : std::nullopt;
    if (!node["from"] || !node["to"]) {
      Error(node, label, "a range needs both from and to");
    }
    if (node["steps"]) {
      axis->steps = static_cast<int>(Int(node["steps"], label + ".steps"));
      if (axis->steps < 1) Error(node["steps"], label + ".steps", "must be at least 1");
    } else if (design == SweepDesign::kGrid) {
      Error(node, label, "a range on a grid needs steps (the number of values, ends included)");
    }
    if (node["log"]) {
      try {
        axis->log = node["log"].as<bool>();
      } catch (const YAML::Exception&) {
        Error(node["log"], label + ".log", "expected true or false");
      }
    }
    axis->from = from.value_or(0.0);
    axis->to = to.value_or(0.0);
    if (axis->log && from && to && (axis->from <= 0.0 || axis->to <= 0.0)) {
      Error(node, label, "a log range needs from > 0 and to > 0");
    }
  }

  // a node as `--set key=value` takes it: a scalar as written, anything else in flow style
  static std::string FlowText(const YAML::Node& node) {
    if (node.IsScalar()) return node.Scalar();
    YAML::Emitter out;
    out << YAML::Flow << node;
    return out.c_str();
  }

  std::string base_dir_;
};

}  // namespace

SweepSpec LoadSweepString(const std::string& yaml, const std::string& file,
                          const std::string& base_dir) {
  const YAML::Node root = ParseYamlDocument(yaml, file);
  return SweepReader(file, base_dir).Read(root);
}

SweepSpec LoadSweepFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw ScenarioError({Diagnostic{SourceLocation{path, 0, 0}, "", "cannot read the sweep file"}});
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::string dir = fs::absolute(path).parent_path().string();
  return LoadSweepString(text.str(), path, dir);
}

}  // namespace tacsim
