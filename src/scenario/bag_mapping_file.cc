#include "scenario/bag_mapping_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "metrics/flight_csv.h"
#include "scenario/did_you_mean.h"
#include "scenario/yaml_file_reader.h"
#include "scenario/yaml_read_archive.h"

namespace tacsim {
namespace {

using metrics::BagMapping;
using metrics::BagPoseRole;
using metrics::QuaternionOrder;

const std::vector<std::string> kTopKeys = {"stamp",  "trackball", "trackball_x13", "joints",
                                           "ee_imu", "body_pose", "wall_pose",     "in_contact"};
const std::vector<std::string> kTrackballKeys = {"topic", "units", "axes"};
const std::vector<std::string> kJointKeys = {"topic",          "linear",         "revolute",
                                             "linear_units",   "revolute_units", "revolute_sign",
                                             "linear_positive"};
const std::vector<std::string> kImuKeys = {"topic", "quaternion_order"};
const std::vector<std::string> kPoseKeys = {"topic", "quaternion_order", "position_units"};
const std::vector<std::string> kContactKeys = {"topic"};  // also trackball_x13

// collects the problems of one mapping file, each at its node's position
class MappingReader : YamlFileReader {
 public:
  explicit MappingReader(std::string file) : YamlFileReader(std::move(file)) {}

  BagMapping Read(const YAML::Node& root) {
    BagMapping map;
    map.source = file();
    if (!root.IsMap()) {
      Error(root, "", "a mapping file is a map of roles (trackball:, joints:, ee_imu:, ...)");
      Throw();
    }
    CheckKeys(root, "", kTopKeys);
    if (root["stamp"]) {
      const std::string s = Choice(root["stamp"], "stamp", {"header", "receive"});
      map.stamp = s == "receive" ? metrics::BagStamp::kReceive : metrics::BagStamp::kHeader;
    }
    if (const YAML::Node n = Section(root, "trackball", kTrackballKeys)) ReadTrackball(n, &map);
    if (const YAML::Node n = Section(root, "trackball_x13", kContactKeys)) {
      Topic(n, "trackball_x13", &map.trackball_x13_topic, /*may_be_empty=*/true);
    }
    if (const YAML::Node n = Section(root, "joints", kJointKeys)) ReadJoints(n, &map);
    if (const YAML::Node n = Section(root, "ee_imu", kImuKeys)) {
      Topic(n, "ee_imu", &map.imu_topic);
      if (n["quaternion_order"]) map.imu_quaternion_order = Order(n, "ee_imu");
    }
    if (const YAML::Node n = Section(root, "body_pose", kPoseKeys))
      ReadPose(n, "body_pose", &map.body);
    if (const YAML::Node n = Section(root, "wall_pose", kPoseKeys))
      ReadPose(n, "wall_pose", &map.wall);
    if (const YAML::Node n = Section(root, "in_contact", kContactKeys)) {
      Topic(n, "in_contact", &map.in_contact_topic, /*may_be_empty=*/true);
    }
    if (has_errors()) Throw();
    return map;
  }

 private:
  void ReadTrackball(const YAML::Node& n, BagMapping* map) {
    Topic(n, "trackball", &map->trackball_topic);
    if (n["units"])
      map->trackball_in_counts = Choice(n["units"], "trackball.units", {"m", "counts"}) == "counts";
    if (n["axes"]) {
      const std::string axes = Scalar(n["axes"], "trackball.axes");
      try {
        metrics::ParseTrackballAxisMap(axes);
        map->trackball_axes = axes;
      } catch (const std::invalid_argument& e) {
        Error(n["axes"], "trackball.axes", e.what());
      }
    }
  }

  void ReadJoints(const YAML::Node& n, BagMapping* map) {
    Topic(n, "joints", &map->joints_topic);
    if (n["linear"]) JointRef(n["linear"], "joints.linear", &map->linear_joint, &map->linear_index);
    if (n["revolute"]) {
      JointRef(n["revolute"], "joints.revolute", &map->revolute_joint, &map->revolute_index);
    }
    if (n["linear_units"]) {
      map->linear_scale =
          Choice(n["linear_units"], "joints.linear_units", {"m", "mm"}) == "mm" ? 1e-3 : 1.0;
    }
    if (n["revolute_units"]) {
      map->revolute_scale =
          Choice(n["revolute_units"], "joints.revolute_units", {"rad", "deg"}) == "deg"
              ? 3.14159265358979323846 / 180.0
              : 1.0;
    }
    if (n["revolute_sign"]) {
      map->revolute_paper_sign =
          Choice(n["revolute_sign"], "joints.revolute_sign", {"code", "paper"}) == "paper";
    }
    if (n["linear_positive"]) {
      map->linear_compression_positive = Choice(n["linear_positive"], "joints.linear_positive",
                                                {"extension", "compression"}) == "compression";
    }
  }

  void ReadPose(const YAML::Node& n, const std::string& role, BagPoseRole* pose) {
    Topic(n, role, &pose->topic);
    if (n["quaternion_order"]) pose->quaternion_order = Order(n, role);
    if (n["position_units"]) {
      pose->position_scale =
          Choice(n["position_units"], role + ".position_units", {"m", "mm"}) == "mm" ? 1e-3 : 1.0;
    }
  }

  // a role's map (its keys checked), or an empty node when the file leaves the role as it is
  YAML::Node Section(const YAML::Node& root, const std::string& role,
                     const std::vector<std::string>& keys) {
    const YAML::Node n = root[role];
    if (!n) return YAML::Node();
    if (!n.IsMap()) {
      Error(n, role, "expected a map (topic: ...), got " + YamlReadArchive::Describe(n));
      return YAML::Node();
    }
    CheckKeys(n, role + ".", keys);
    return n;
  }

  void Topic(const YAML::Node& n, const std::string& role, std::string* topic,
             bool may_be_empty = false) {
    if (!n["topic"]) return;
    const std::string text = n["topic"].IsNull() ? "" : Scalar(n["topic"], role + ".topic");
    if (text.empty() && !may_be_empty) {
      Error(n["topic"], role + ".topic", "a required role needs a topic");
    } else if (!text.empty() && text[0] != '/') {
      Error(n["topic"], role + ".topic", "a topic name starts with '/': '" + text + "'");
    } else {
      *topic = text;
    }
  }

  QuaternionOrder Order(const YAML::Node& n, const std::string& role) {
    return Choice(n["quaternion_order"], role + ".quaternion_order", {"xyzw", "wxyz"}) == "wxyz"
               ? QuaternionOrder::kWxyz
               : QuaternionOrder::kXyzw;
  }

  // a joint given by name, or by its index in position[]
  void JointRef(const YAML::Node& n, const std::string& key, std::string* name, int* index) {
    const std::string text = Scalar(n, key);
    if (text.empty()) return;
    if (std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      if (text.size() > 3) {
        Error(n, key, "joint index out of range: " + text);
        return;
      }
      *index = std::stoi(text);
      name->clear();
    } else {
      *name = text;
    }
  }

  std::string Choice(const YAML::Node& n, const std::string& key,
                     const std::vector<std::string>& valid) {
    const std::string text = Scalar(n, key);
    if (std::find(valid.begin(), valid.end(), text) != valid.end()) return text;
    if (n.IsScalar()) {
      std::string message = "'" + text + "' is not one of " + JoinWords(valid);
      const std::string suggestion = ClosestMatch(text, valid);
      if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
      Error(n, key, message);
    }
    return valid.front();
  }

  std::string Scalar(const YAML::Node& n, const std::string& key) {
    if (!n.IsScalar()) {
      Error(n, key, "expected a scalar, got " + YamlReadArchive::Describe(n));
      return "";
    }
    return n.Scalar();
  }

  void CheckKeys(const YAML::Node& map, const std::string& prefix,
                 const std::vector<std::string>& known) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = it->first.as<std::string>("");
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      Error(it->first, prefix + key, UnknownKeyMessage(key, known));
    }
  }
};

}  // namespace

metrics::BagMapping LoadBagMappingString(const std::string& yaml, const std::string& file) {
  const YAML::Node root = ParseYamlDocument(yaml, file);
  if (root.IsNull()) return metrics::BagMapping{file};  // an empty file: the defaults
  return MappingReader(file).Read(root);
}

metrics::BagMapping LoadBagMappingFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw ScenarioError(
        {Diagnostic{SourceLocation{path, 0, 0}, "", "cannot read the mapping file"}});
  }
  std::stringstream text;
  text << in.rdbuf();
  return LoadBagMappingString(text.str(), path);
}

}  // namespace tacsim
