#pragma once
// JSON Schemas (encoding jsonschema) of the Foxglove message types a run's run.mcap uses, with
// the field names, types and required lists of Foxglove's published schemas (foxglove.Time,
// Vector3, Quaternion, Pose, Color and the primitives nested in each, as Foxglove publishes them),
// so Foxglove's 3-D, Plot and Log panels read the JSON messages.

#include <string>
#include <vector>

namespace tacsim::metrics {

/// The schema text of `name`: foxglove.FrameTransform, foxglove.PoseInFrame,
/// foxglove.PosesInFrame, foxglove.SceneUpdate or foxglove.Log; throws std::invalid_argument for
/// another name.
std::string FoxgloveSchema(const std::string& name);

/// A flat object schema titled `title` with one number property per name, all required (the
/// log.csv channels).
std::string NumberRecordSchema(const std::string& title, const std::vector<std::string>& names);

}  // namespace tacsim::metrics
