#include "metrics/foxglove_schemas.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace tacsim::metrics {
namespace {
using Json = nlohmann::ordered_json;

Json Number() { return {{"type", "number"}}; }
Json Integer(bool unsigned_value) {
  Json j = {{"type", "integer"}};
  if (unsigned_value) j["minimum"] = 0;
  return j;
}
Json Array(const Json& items) { return {{"type", "array"}, {"items", items}}; }
Json Enum(const std::string& title, const std::vector<std::string>& values) {
  Json one_of = Json::array();
  for (size_t i = 0; i < values.size(); ++i) one_of.push_back({{"title", values[i]}, {"const", i}});
  return {{"title", title}, {"oneOf", one_of}};
}

// an object schema; `required` is every property, as in Foxglove's schemas
Json Object(const std::string& title, const Json& properties) {
  Json j;
  if (!title.empty()) j["title"] = title;
  j["type"] = "object";
  j["properties"] = properties;
  Json required = Json::array();
  for (const auto& item : properties.items()) required.push_back(item.key());
  j["required"] = required;
  return j;
}

Json Time(const std::string& title) {
  Json nsec = {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}};
  Json sec = title == "time" ? Integer(true) : Integer(false);
  Json j = {{"type", "object"}, {"title", title}, {"properties", {{"sec", sec}, {"nsec", nsec}}}};
  return j;  // Foxglove's time and duration carry no required list
}
Json Xyz(const std::string& title) {
  return Object(title, {{"x", Number()}, {"y", Number()}, {"z", Number()}});
}
Json Vector3() { return Xyz("foxglove.Vector3"); }
Json Quaternion() {
  return Object("foxglove.Quaternion",
                {{"x", Number()}, {"y", Number()}, {"z", Number()}, {"w", Number()}});
}
Json Pose() {
  return Object("foxglove.Pose", {{"position", Vector3()}, {"orientation", Quaternion()}});
}
Json Color() {
  return Object("foxglove.Color",
                {{"r", Number()}, {"g", Number()}, {"b", Number()}, {"a", Number()}});
}

Json SceneEntity() {
  const Json pose = Pose(), color = Color();
  const Json point3 = Xyz("foxglove.Point3");
  const Json colors = Array(color), indices = Array(Integer(true));
  const Json boolean = {{"type", "boolean"}}, string = {{"type", "string"}};
  Json models = Object("foxglove.ModelPrimitive", {{"pose", pose},
                                                   {"scale", Vector3()},
                                                   {"color", color},
                                                   {"override_color", boolean},
                                                   {"url", string},
                                                   {"media_type", string},
                                                   {"data", string}});
  models["properties"]["data"]["contentEncoding"] = "base64";
  return Object(
      "foxglove.SceneEntity",
      {{"timestamp", Time("time")},
       {"frame_id", string},
       {"id", string},
       {"lifetime", Time("duration")},
       {"frame_locked", boolean},
       {"metadata", Array(Object("foxglove.KeyValuePair", {{"key", string}, {"value", string}}))},
       {"arrows", Array(Object("foxglove.ArrowPrimitive", {{"pose", pose},
                                                           {"shaft_length", Number()},
                                                           {"shaft_diameter", Number()},
                                                           {"head_length", Number()},
                                                           {"head_diameter", Number()},
                                                           {"color", color}}))},
       {"cubes", Array(Object("foxglove.CubePrimitive",
                              {{"pose", pose}, {"size", Vector3()}, {"color", color}}))},
       {"spheres", Array(Object("foxglove.SpherePrimitive",
                                {{"pose", pose}, {"size", Vector3()}, {"color", color}}))},
       {"cylinders", Array(Object("foxglove.CylinderPrimitive", {{"pose", pose},
                                                                 {"size", Vector3()},
                                                                 {"bottom_scale", Number()},
                                                                 {"top_scale", Number()},
                                                                 {"color", color}}))},
       {"lines",
        Array(Object("foxglove.LinePrimitive",
                     {{"type", Enum("foxglove.LineType", {"LINE_STRIP", "LINE_LOOP", "LINE_LIST"})},
                      {"pose", pose},
                      {"thickness", Number()},
                      {"scale_invariant", boolean},
                      {"points", Array(point3)},
                      {"color", color},
                      {"colors", colors},
                      {"indices", indices}}))},
       {"triangles", Array(Object("foxglove.TriangleListPrimitive", {{"pose", pose},
                                                                     {"points", Array(point3)},
                                                                     {"color", color},
                                                                     {"colors", colors},
                                                                     {"indices", indices}}))},
       {"texts", Array(Object("foxglove.TextPrimitive", {{"pose", pose},
                                                         {"billboard", boolean},
                                                         {"font_size", Number()},
                                                         {"scale_invariant", boolean},
                                                         {"color", color},
                                                         {"text", string}}))},
       {"models", Array(models)}});
}

Json SceneUpdate() {
  const Json deletion =
      Object("foxglove.SceneEntityDeletion",
             {{"timestamp", Time("time")},
              {"type", Enum("foxglove.SceneEntityDeletionType", {"MATCHING_ID", "ALL"})},
              {"id", {{"type", "string"}}}});
  return Object("foxglove.SceneUpdate",
                {{"deletions", Array(deletion)}, {"entities", Array(SceneEntity())}});
}

Json Log() {
  const Json string = {{"type", "string"}};
  return Object("foxglove.Log",
                {{"timestamp", Time("time")},
                 {"level", Enum("foxglove.LogLevel",
                                {"UNKNOWN", "DEBUG", "INFO", "WARNING", "ERROR", "FATAL"})},
                 {"message", string},
                 {"name", string},
                 {"file", string},
                 {"line", Integer(true)}});
}

}  // namespace

std::string FoxgloveSchema(const std::string& name) {
  const Json string = {{"type", "string"}};
  Json schema;
  if (name == "foxglove.FrameTransform") {
    schema = Object(name, {{"timestamp", Time("time")},
                           {"parent_frame_id", string},
                           {"child_frame_id", string},
                           {"translation", Vector3()},
                           {"rotation", Quaternion()}});
  } else if (name == "foxglove.PoseInFrame") {
    schema = Object(name, {{"timestamp", Time("time")}, {"frame_id", string}, {"pose", Pose()}});
  } else if (name == "foxglove.PosesInFrame") {
    schema =
        Object(name, {{"timestamp", Time("time")}, {"frame_id", string}, {"poses", Array(Pose())}});
  } else if (name == "foxglove.SceneUpdate") {
    schema = SceneUpdate();
  } else if (name == "foxglove.Log") {
    schema = Log();
  } else {
    throw std::invalid_argument("no Foxglove schema " + name);
  }
  return schema.dump();
}

std::string NumberRecordSchema(const std::string& title, const std::vector<std::string>& names) {
  Json properties = Json::object();
  for (const std::string& name : names) properties[name] = Number();
  return Object(title, properties).dump();
}

}  // namespace tacsim::metrics
