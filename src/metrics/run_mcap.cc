#include "metrics/run_mcap.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>

#include "core/rotation.h"
#include "metrics/contact_truth.h"
#include "metrics/foxglove_json.h"
#include "metrics/foxglove_schemas.h"
#include "rosbag/bag_error.h"
#include "rosbag/mcap_file_writer.h"

namespace tacsim::metrics {
namespace {
using fox::Json;

// topic -> schema, in declaration order
const std::vector<std::pair<std::string, std::string>>& TopicSchemas() {
  static const std::vector<std::pair<std::string, std::string>> topics = {
      {"/tacsim/tf/body", "foxglove.FrameTransform"},
      {"/tacsim/tf/plate", "foxglove.FrameTransform"},
      {"/tacsim/tf/wall", "foxglove.FrameTransform"},
      {"/tacsim/tf/S", "foxglove.FrameTransform"},
      {"/tacsim/scene", "foxglove.SceneUpdate"},
      {"/tacsim/log", "tacsim.LogRow"},
      {"/tacsim/tcp/true", "foxglove.PoseInFrame"},
      {"/tacsim/tcp/estimate", "foxglove.PoseInFrame"},
      {"/tacsim/body/true", "foxglove.PoseInFrame"},
      {"/tacsim/body/estimate", "foxglove.PoseInFrame"},
      {"/tacsim/tcp/physical", "foxglove.PoseInFrame"},
      {"/tacsim/path/tcp_true", "foxglove.PosesInFrame"},
      {"/tacsim/path/tcp_estimate", "foxglove.PosesInFrame"},
      {"/tacsim/path/body_true", "foxglove.PosesInFrame"},
      {"/tacsim/path/body_estimate", "foxglove.PosesInFrame"},
      {"/tacsim/path/tcp_physical", "foxglove.PosesInFrame"},
      {"/tacsim/mocap/body", "foxglove.PoseInFrame"},
      {"/tacsim/mocap/wall", "foxglove.PoseInFrame"},
      {"/tacsim/truth/body", "foxglove.PoseInFrame"},
      {"/tacsim/truth/tcp", "foxglove.PoseInFrame"},
      {"/tacsim/truth/wall", "foxglove.PoseInFrame"},
      {"/tacsim/events", "foxglove.Log"},
      {"/tacsim/faults", "foxglove.Log"},
  };
  return topics;
}

constexpr std::int64_t kNsPerUs = 1000;

// foxglove.FrameTransform (frame names are plain identifiers: no escaping needed)
std::string Transform(std::int64_t t_ns, const char* parent, const char* child,
                      const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  std::string text = "{\"timestamp\":";
  fox::AppendTime(&text, t_ns);
  text += std::string(",\"parent_frame_id\":\"") + parent + "\",\"child_frame_id\":\"" + child +
          "\",\"translation\":";
  fox::AppendVec3(&text, p);
  text += ",\"rotation\":";
  fox::AppendQuat(&text, q);
  return text + "}";
}

// foxglove.PoseInFrame in `frame` (S or world)
std::string PoseText(std::int64_t t_ns, const char* frame, const Eigen::Vector3d& p,
                     const Eigen::Quaterniond& q) {
  std::string text = "{\"timestamp\":";
  fox::AppendTime(&text, t_ns);
  text += std::string(",\"frame_id\":\"") + frame + "\",\"pose\":{\"position\":";
  fox::AppendVec3(&text, p);
  text += ",\"orientation\":";
  fox::AppendQuat(&text, q);
  return text + "}}";
}

Eigen::Quaterniond Yaw(double rad) { return Eigen::Quaterniond(Rz(rad)); }

// the estimator's and the truth's poses in S of one row from t_c on
struct PoseInS {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

// a PosesInFrame message in S, pose by pose
class PosesText {
 public:
  explicit PosesText(std::int64_t t_ns) : text_("{\"timestamp\":") {
    fox::AppendTime(&text_, t_ns);
    text_ += ",\"frame_id\":\"S\",\"poses\":[";
  }
  void Add(const PoseInS& pose) {
    if (count_++ > 0) text_ += ',';
    text_ += "{\"position\":";
    fox::AppendVec3(&text_, pose.p);
    text_ += ",\"orientation\":";
    fox::AppendQuat(&text_, pose.q);
    text_ += '}';
  }
  std::string Text() const { return text_ + "]}"; }

 private:
  std::string text_;
  size_t count_ = 0;
};
struct PosesInS {
  PoseInS tcp_true, tcp_est, body_true, body_est;
  PoseInS tcp_physical;  ///< the simulated tip p_WO expressed in S
  bool est_valid = false;
};

PosesInS PosesOf(const LogRow& row, const WallFrameTruth& truth, const TrueWallFrame& frame) {
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  PosesInS p;
  p.tcp_true = {truth.p_SO, identity};
  p.tcp_physical = {frame.R_WS.transpose() * (row.p_WO - frame.p_WS), identity};
  p.body_true = {truth.p_SB, Yaw(truth.gamma_SB_rad)};
  p.tcp_est = {row.p_SO_est, identity};
  p.body_est = {row.p_SB_est, Yaw(row.gamma_SB_est_rad)};
  p.est_valid = row.est_valid;
  return p;
}

bool IsFaultWindow(const EventRecord& e) {
  return e.Is(RunEventType::kFaultStart) || e.Is(RunEventType::kFaultStop);
}

// foxglove.Log level: run failures are errors, faults and lost contact warnings, the rest info
int LevelOf(const EventRecord& e) {
  if (e.Is(RunEventType::kRunFailed)) return 4;
  if (IsFaultWindow(e) || e.Is(control::MissionEventType::kContactLost)) return 3;
  return 2;
}

// a CSV number as a JSON number: the text itself where it is one (log.csv writes full
// precision, so the value is the file's), null for nan and inf
bool IsJsonNumber(const char* p, const char* end) {
  if (p < end && *p == '-') ++p;
  if (p == end || !std::isdigit(static_cast<unsigned char>(*p))) return false;
  if (*p == '0' && p + 1 < end && std::isdigit(static_cast<unsigned char>(p[1]))) return false;
  while (p < end && std::isdigit(static_cast<unsigned char>(*p))) ++p;
  if (p < end && *p == '.') {
    if (++p == end || !std::isdigit(static_cast<unsigned char>(*p))) return false;
    while (p < end && std::isdigit(static_cast<unsigned char>(*p))) ++p;
  }
  if (p < end && (*p == 'e' || *p == 'E')) {
    if (++p < end && (*p == '+' || *p == '-')) ++p;
    if (p == end || !std::isdigit(static_cast<unsigned char>(*p))) return false;
    while (p < end && std::isdigit(static_cast<unsigned char>(*p))) ++p;
  }
  return p == end;
}

// {"column": value, ...} of one log.csv line, spliced from its text (no number is reformatted)
std::string LogRecordJson(const std::vector<std::string>& columns, const std::string& line) {
  std::string json = "{";
  json.reserve(line.size() + 24 * columns.size());
  size_t start = 0;
  for (size_t c = 0; c < columns.size(); ++c) {
    const size_t comma = std::min(line.find(',', start), line.size());
    if (c > 0) json += ',';
    json += '"' + columns[c] + "\":";
    const char* field = line.data() + start;
    if (start < line.size() && IsJsonNumber(field, line.data() + comma)) {
      json.append(field, comma - start);
    } else {
      json += "null";
    }
    start = comma + 1;
  }
  return json + "}";
}

class RunMcapWriter {
 public:
  RunMcapWriter(const RunMcapInput& input, const std::string& path) : in_(input), file_(path, "") {
    for (const auto& [topic, schema] : TopicSchemas()) {
      if (schema_ids_.count(schema) == 0) {
        const std::string text = schema == "tacsim.LogRow" ? NumberRecordSchema(schema, in_.columns)
                                                           : FoxgloveSchema(schema);
        schema_ids_[schema] = file_.AddSchema(schema, "jsonschema", text);
      }
      channels_[topic] = file_.AddChannel(schema_ids_[schema], topic, "json");
    }
  }

  void WriteAll() {
    const size_t contact = in_.phase.t_contact_us >= 0
                               ? FirstRowAt(in_.rows, in_.phase.t_contact_us)
                               : in_.rows.size();
    std::vector<WallFrameTruth> truth;
    if (contact < in_.rows.size()) {
      truth = WallFrameTruthFrom(in_.rows, in_.phase.t_contact_us, in_.scene.ee);
    }
    for (size_t i = 0; i < in_.rows.size(); ++i) {
      const std::int64_t t_ns = in_.rows[i].t_us * kNsPerUs;
      EventsUpTo(in_.rows[i].t_us);
      if (i == 0) Put("/tacsim/scene", t_ns, SceneUpdateJson(in_.scene, t_ns));
      RowMessages(i, t_ns);
      if (i == contact) ContactFrame(contact, truth, t_ns);
      if (i >= contact && i - contact < truth.size()) {
        PhaseMessages(PosesOf(in_.rows[i], truth[i - contact], frame_), t_ns);
      }
    }
    EventsUpTo(INT64_MAX);
    file_.Close();
  }

 private:
  void Put(const std::string& topic, std::int64_t t_ns, const Json& message) {
    PutText(topic, t_ns, message.dump());
  }
  void PutText(const std::string& topic, std::int64_t t_ns, const std::string& text) {
    file_.Write(channels_.at(topic), t_ns, reinterpret_cast<const std::uint8_t*>(text.data()),
                text.size());
  }

  void RowMessages(size_t i, std::int64_t t_ns) {
    const LogRow& row = in_.rows[i];
    PutText("/tacsim/tf/body", t_ns, Transform(t_ns, "world", "body", row.p_WB, row.q_WB));
    PutText(
        "/tacsim/tf/plate", t_ns,
        Transform(t_ns, "body", "plate", PivotInBody(in_.scene.ee, row.d_m), Yaw(row.theta_rad)));
    PutText("/tacsim/tf/wall", t_ns,
            Transform(t_ns, "world", "wall", row.p_W_wall, Yaw(row.yaw_W_wall_rad)));
    PutText("/tacsim/log", t_ns, LogRecordJson(in_.columns, in_.lines.at(i)));
    // the physical truth and, apart from it, the motion capture as the vehicle received it: the
    // row's latest mocap sample, none while a mocap_dropout holds the link down
    const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
    PutText("/tacsim/truth/body", t_ns, PoseText(t_ns, "world", row.p_WB, row.q_WB));
    PutText("/tacsim/truth/tcp", t_ns, PoseText(t_ns, "world", row.p_WO, identity));
    PutText("/tacsim/truth/wall", t_ns,
            PoseText(t_ns, "world", row.p_W_wall, Yaw(row.yaw_W_wall_rad)));
    if ((row.fault_flags & in_.mocap_dropout_flags) != 0) return;
    PutText("/tacsim/mocap/body", t_ns, PoseText(t_ns, "world", row.mocap_p_WB, row.mocap_q_WB));
    PutText("/tacsim/mocap/wall", t_ns,
            PoseText(t_ns, "world", row.mocap_p_W_wall, row.mocap_q_W_wall));
  }

  // S at t_c (the frame of the paths) and the whole paths from t_c to the end of the log
  void ContactFrame(size_t contact, const std::vector<WallFrameTruth>& truth, std::int64_t t_ns) {
    frame_ = TrueWallFrameAt(in_.rows[contact], in_.scene.ee);
    PutText("/tacsim/tf/S", t_ns,
            Transform(t_ns, "world", "S", frame_.p_WS, Eigen::Quaterniond(frame_.R_WS)));
    // PosesInFrame texts written straight (a few thousand poses: as Json values they were a
    // tenth of the export)
    PosesText tcp_true(t_ns), tcp_est(t_ns), body_true(t_ns), body_est(t_ns), tcp_physical(t_ns);
    for (size_t k = 0; k < truth.size(); ++k) {
      const PosesInS p = PosesOf(in_.rows[contact + k], truth[k], frame_);
      tcp_true.Add(p.tcp_true);
      body_true.Add(p.body_true);
      tcp_physical.Add(p.tcp_physical);
      if (!p.est_valid) continue;
      tcp_est.Add(p.tcp_est);
      body_est.Add(p.body_est);
    }
    PutText("/tacsim/path/tcp_true", t_ns, tcp_true.Text());
    PutText("/tacsim/path/tcp_estimate", t_ns, tcp_est.Text());
    PutText("/tacsim/path/body_true", t_ns, body_true.Text());
    PutText("/tacsim/path/body_estimate", t_ns, body_est.Text());
    PutText("/tacsim/path/tcp_physical", t_ns, tcp_physical.Text());
  }

  void PhaseMessages(const PosesInS& p, std::int64_t t_ns) {
    const auto pose = [&](const char* topic, const PoseInS& value) {
      PutText(topic, t_ns, PoseText(t_ns, "S", value.p, value.q));
    };
    pose("/tacsim/tcp/true", p.tcp_true);
    pose("/tacsim/body/true", p.body_true);
    pose("/tacsim/tcp/physical", p.tcp_physical);
    if (!p.est_valid) return;
    pose("/tacsim/tcp/estimate", p.tcp_est);
    pose("/tacsim/body/estimate", p.body_est);
  }

  // every event at or before t_us not written yet, in file order; fault windows also on
  // /tacsim/faults
  void EventsUpTo(std::int64_t t_us) {
    for (; next_event_ < in_.events.size() && in_.events[next_event_].t_us <= t_us; ++next_event_) {
      const EventRecord& e = in_.events[next_event_];
      const std::int64_t t_ns = e.t_us * kNsPerUs;
      const std::string text = e.detail.empty() ? e.type : e.type + ": " + e.detail;
      const bool fault = IsFaultWindow(e);
      Json log = {{"timestamp", fox::Time(t_ns)},
                  {"level", LevelOf(e)},
                  {"message", text},
                  {"name", fault ? "tacsim.faults" : "tacsim.mission"},
                  {"file", "events.csv"},
                  {"line", next_event_ + 2}};  // after the header line
      Put("/tacsim/events", t_ns, log);
      if (!fault) continue;
      log["message"] =
          (e.Is(RunEventType::kFaultStart) ? "fault window opens: " : "fault window closes: ") +
          e.detail;
      Put("/tacsim/faults", t_ns, log);
    }
  }

  const RunMcapInput& in_;
  rosbag::McapFileWriter file_;
  std::map<std::string, std::uint16_t> schema_ids_, channels_;
  size_t next_event_ = 0;
  TrueWallFrame frame_;  ///< S, from the contact row on
};

}  // namespace

const std::vector<std::string>& RunMcapTopics() {
  static const std::vector<std::string> topics = [] {
    std::vector<std::string> names;
    for (const auto& topic : TopicSchemas()) names.push_back(topic.first);
    return names;
  }();
  return topics;
}

void WriteRunMcap(const RunMcapInput& input, const std::string& path) {
  const std::string temporary = path + ".tmp";
  try {
    RunMcapWriter writer(input, temporary);
    writer.WriteAll();
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw rosbag::BagError(path + ": cannot write (rename failed)");
  }
}

}  // namespace tacsim::metrics
