#include "onboard/flight_record.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace tacsim::onboard {
namespace {

constexpr const char* kFormatLine = "tacsim-flight-record 1";

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

std::string Number(int64_t value) { return std::to_string(value); }

// Walks a Serialize list and hands every leaf field with its dotted key to `leaf`.
template <typename Leaf>
class FlatArchive {
 public:
  FlatArchive(std::string prefix, Leaf* leaf) : prefix_(std::move(prefix)), leaf_(leaf) {}

  template <typename T>
  void Visit(const char* key, T* field, const char* /*doc*/) {
    const std::string name = prefix_ + key;
    if constexpr (std::is_class_v<T> && !std::is_same_v<T, std::string> && !IsArray<T>::value &&
                  !std::is_same_v<T, std::optional<double>>) {
      FlatArchive<Leaf> nested(name + ".", leaf_);
      field->Serialize(&nested);
    } else {
      (*leaf_)(name, field);
    }
  }

 private:
  template <typename T>
  struct IsArray : std::false_type {};
  template <size_t N>
  struct IsArray<std::array<double, N>> : std::true_type {};

  std::string prefix_;
  Leaf* leaf_;
};

template <typename Struct, typename Leaf>
void VisitFields(const std::string& prefix, Struct* value, Leaf* leaf) {
  FlatArchive<Leaf> archive(prefix, leaf);
  value->Serialize(&archive);
}

// --- writing a field's value
std::string ValueText(const bool* v) { return *v ? "true" : "false"; }
std::string ValueText(const int* v) { return std::to_string(*v); }
std::string ValueText(const int64_t* v) { return std::to_string(*v); }
std::string ValueText(const double* v) { return Number(*v); }
std::string ValueText(const std::string* v) { return *v; }
[[maybe_unused]] std::string ValueText(const std::optional<double>* v) {
  return v->has_value() ? Number(**v) : "none";
}
template <size_t N>
std::string ValueText(const std::array<double, N>* v) {
  std::string text;
  for (size_t i = 0; i < N; ++i) text += (i ? " " : "") + Number((*v)[i]);
  return text;
}

// --- reading one
bool ParseDouble(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *out = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && errno != ERANGE;
}

bool ParseInt64(const std::string& text, int64_t* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *out = std::strtoll(text.c_str(), &end, 10);
  return end != text.c_str() && *end == '\0' && errno != ERANGE;
}

std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> words;
  size_t at = 0;
  while (at < text.size()) {
    const size_t begin = text.find_first_not_of(" \t\r", at);
    if (begin == std::string::npos) break;
    const size_t end = text.find_first_of(" \t\r", begin);
    words.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    at = end == std::string::npos ? text.size() : end;
  }
  return words;
}

bool ParseValue(const std::string& t, bool* v) {
  if (t != "true" && t != "false") return false;
  *v = t == "true";
  return true;
}
bool ParseValue(const std::string& t, int* v) {
  int64_t wide = 0;
  if (!ParseInt64(t, &wide)) return false;
  *v = static_cast<int>(wide);
  return static_cast<int64_t>(*v) == wide;
}
bool ParseValue(const std::string& t, int64_t* v) { return ParseInt64(t, v); }
bool ParseValue(const std::string& t, double* v) { return ParseDouble(t, v); }
bool ParseValue(const std::string& t, std::string* v) {
  *v = t;
  return true;
}
[[maybe_unused]] bool ParseValue(const std::string& t, std::optional<double>* v) {
  if (t == "none") {
    v->reset();
    return true;
  }
  double value = 0.0;
  if (!ParseDouble(t, &value)) return false;
  *v = value;
  return true;
}
template <size_t N>
bool ParseValue(const std::string& t, std::array<double, N>* v) {
  const std::vector<std::string> words = Words(t);
  if (words.size() != N) return false;
  for (size_t i = 0; i < N; ++i) {
    if (!ParseDouble(words[i], &(*v)[i])) return false;
  }
  return true;
}

// the airframe and the loop rate have no Serialize list: their keys are listed here
struct AirframeFields {
  control::AirframeModel* airframe;
  int64_t* loop_rate_hz;

  template <typename Visit>
  void ForEach(Visit* visit) {
    visit->Field("airframe.mass_kg", &airframe->mass_kg);
    for (int r = 0; r < 3; ++r) {
      std::array<double, 3> row{airframe->inertia_B_kgm2(r, 0), airframe->inertia_B_kgm2(r, 1),
                                airframe->inertia_B_kgm2(r, 2)};
      if (visit->Field("airframe.inertia_B_kgm2.row" + std::to_string(r), &row)) {
        for (int c = 0; c < 3; ++c) airframe->inertia_B_kgm2(r, c) = row[c];
      }
    }
    for (int i = 0; i < 4; ++i) {
      Rotor& rotor = airframe->rotors[i];
      std::array<double, 3> values{rotor.x_m, rotor.y_m, rotor.yaw_sign};
      if (visit->Field("airframe.rotor" + std::to_string(i), &values)) {
        rotor = Rotor{values[0], values[1], values[2]};
      }
    }
    visit->Field("airframe.torque_coeff_m", &airframe->torque_coeff_m);
    visit->Field("airframe.max_thrust_n", &airframe->max_thrust_n);
    visit->Field("loop_rate_hz", loop_rate_hz);
  }
};

// the vehicle's collision outline (the approach turn's clearance limit)
struct OutlineFields {
  VehicleOutline* outline;

  template <typename Visit>
  void ForEach(Visit* visit) {
    std::array<double, 3> half{outline->frame_half_m.x(), outline->frame_half_m.y(),
                               outline->frame_half_m.z()};
    if (visit->Field("outline.frame_half_m", &half)) {
      outline->frame_half_m = Eigen::Vector3d(half[0], half[1], half[2]);
    }
    visit->Field("outline.rotor_arm_m", &outline->rotor_arm_m);
    visit->Field("outline.rotor_z_m", &outline->rotor_z_m);
    visit->Field("outline.rotor_radius_m", &outline->rotor_radius_m);
    visit->Field("outline.rotor_half_thickness_m", &outline->rotor_half_thickness_m);
    visit->Field("outline.leg_offset_m", &outline->leg_offset_m);
    visit->Field("outline.leg_top_z_m", &outline->leg_top_z_m);
    visit->Field("outline.leg_bottom_z_m", &outline->leg_bottom_z_m);
    visit->Field("outline.leg_radius_m", &outline->leg_radius_m);
  }
};

// one visitor for every field of the configuration, Serialize-listed or not
template <typename OnField>
void ForEachConfigField(FlightStackConfig* config, OnField* on_field) {
  auto leaf = [&](const std::string& key, auto* field) { on_field->Field(key, field); };
  VisitFields("estimator.", &config->estimator, &leaf);
  VisitFields("mission.", &config->mission, &leaf);
  VisitFields("flight_control.", &config->flight_control, &leaf);
  AirframeFields{&config->airframe, &config->loop_rate_hz}.ForEach(on_field);
  OutlineFields{&config->outline}.ForEach(on_field);
}

struct ConfigWriter {
  std::string* text;
  template <typename T>
  bool Field(const std::string& key, T* field) {
    *text += "config " + key + " " + ValueText(field) + "\n";
    return false;
  }
};

struct ConfigReader {
  const std::string& key;
  const std::string& value;
  bool found = false;
  bool ok = true;
  template <typename T>
  bool Field(const std::string& name, T* field) {
    if (found || name != key) return false;
    found = true;
    ok = ParseValue(value, field);
    return ok;
  }
};

void Append(std::string* line, std::initializer_list<double> values) {
  for (double value : values) *line += " " + Number(value);
}

void Append(std::string* line, const Eigen::Quaterniond& q) {
  Append(line, {q.w(), q.x(), q.y(), q.z()});
}

// t, q_WI, phi, theta: as WordCursor::Attitude reads them
void Append(std::string* line, const AttitudeSample& attitude) {
  *line += " " + Number(attitude.t_us);
  Append(line, attitude.q_WI);
  Append(line, {attitude.phi_rad, attitude.theta_rad});
}

// reads the numbers of one stream from words[*at...]
class WordCursor {
 public:
  WordCursor(const std::vector<std::string>& words, size_t at) : words_(words), at_(at) {}
  bool Double(double* out) { return at_ < words_.size() && ParseDouble(words_[at_++], out); }
  bool Int(int64_t* out) { return at_ < words_.size() && ParseInt64(words_[at_++], out); }
  bool Quaternion(Eigen::Quaterniond* q) {
    double w, x, y, z;
    if (!Double(&w) || !Double(&x) || !Double(&y) || !Double(&z)) return false;
    *q = Eigen::Quaterniond(w, x, y, z);
    return true;
  }
  bool Vector(Eigen::Vector3d* v) { return Double(&v->x()) && Double(&v->y()) && Double(&v->z()); }
  bool Attitude(AttitudeSample* s) {
    return Int(&s->t_us) && Quaternion(&s->q_WI) && Double(&s->phi_rad) && Double(&s->theta_rad);
  }
  bool AtEnd() const { return at_ >= words_.size(); }
  const std::string& Peek() const { return words_[at_]; }
  void Skip() { ++at_; }

 private:
  const std::vector<std::string>& words_;
  size_t at_;
};

bool ReadStream(const std::string& stream, WordCursor* in, FlightRecordTick* tick) {
  SensorReadings& s = tick->latest;
  SensorFlags& f = tick->fresh;
  if (stream == "tb") {
    f.trackball[0] = f.trackball[1] = true;
    return in->Int(&s.trackball[0].t_us) && in->Int(&s.trackball[0].counts_x) &&
           in->Int(&s.trackball[0].counts_z) && in->Int(&s.trackball[1].t_us) &&
           in->Int(&s.trackball[1].counts_x) && in->Int(&s.trackball[1].counts_z);
  }
  if (stream == "joints") {
    f.joints = true;
    return in->Int(&s.joints.t_us) && in->Double(&s.joints.d_m) &&
           in->Double(&s.joints.d_vel_mps) && in->Double(&s.joints.theta_rad) &&
           in->Double(&s.joints.theta_vel_radps);
  }
  if (stream == "ee") {
    f.ee_attitude = true;
    return in->Attitude(&s.ee_attitude);
  }
  if (stream == "bimu") {
    f.body_imu = true;
    return in->Int(&s.body_imu.t_us) && in->Vector(&s.body_imu.gyro_radps) &&
           in->Vector(&s.body_imu.accel_mps2);
  }
  if (stream == "batt") {
    f.body_attitude = true;
    return in->Attitude(&s.body_attitude);
  }
  if (stream == "mocap") {
    f.mocap_body = true;
    return in->Int(&s.mocap_body.t_us) && in->Vector(&s.mocap_body.p_W) &&
           in->Quaternion(&s.mocap_body.q_W);
  }
  return false;
}

}  // namespace

std::string FormatFlightRecordHeader(const FlightStackConfig& config,
                                     const control::MissionSetup& setup) {
  std::string text = std::string(kFormatLine) + "\n";
  FlightStackConfig copy = config;  // the Serialize lists take non-const pointers
  ConfigWriter writer{&text};
  ForEachConfigField(&copy, &writer);
  const Eigen::Vector3d& p = setup.p_WO_approach_target;
  text += "setup " + Number(p.x()) + " " + Number(p.y()) + " " + Number(p.z()) + " " +
          (setup.approach_yaw_rad ? Number(*setup.approach_yaw_rad) : "none") + "\n";
  return text;
}

std::string FormatFlightRecordTick(const FlightRecordTick& tick) {
  const SensorReadings& s = tick.latest;
  const SensorFlags& f = tick.fresh;
  std::string line =
      "tick " + Number(static_cast<int64_t>(tick.tick)) + (tick.mocap_link_up ? " 1" : " 0");
  if (f.trackball[0]) {
    line += " tb " + Number(s.trackball[0].t_us) + " " + Number(s.trackball[0].counts_x) + " " +
            Number(s.trackball[0].counts_z) + " " + Number(s.trackball[1].t_us) + " " +
            Number(s.trackball[1].counts_x) + " " + Number(s.trackball[1].counts_z);
  }
  if (f.joints) {
    line += " joints " + Number(s.joints.t_us);
    Append(&line, {s.joints.d_m, s.joints.d_vel_mps, s.joints.theta_rad, s.joints.theta_vel_radps});
  }
  if (f.ee_attitude) {
    line += " ee";
    Append(&line, s.ee_attitude);
  }
  if (f.body_imu) {
    const ImuSample& imu = s.body_imu;
    line += " bimu " + Number(imu.t_us);
    Append(&line, {imu.gyro_radps.x(), imu.gyro_radps.y(), imu.gyro_radps.z(), imu.accel_mps2.x(),
                   imu.accel_mps2.y(), imu.accel_mps2.z()});
  }
  if (f.body_attitude) {
    line += " batt";
    Append(&line, s.body_attitude);
  }
  if (f.mocap_body) {
    line += " mocap " + Number(s.mocap_body.t_us);
    Append(&line, {s.mocap_body.p_W.x(), s.mocap_body.p_W.y(), s.mocap_body.p_W.z()});
    Append(&line, s.mocap_body.q_W);
  }
  line += " out";
  Append(&line, {tick.rotor_thrust_n[0], tick.rotor_thrust_n[1], tick.rotor_thrust_n[2],
                 tick.rotor_thrust_n[3]});
  line += " " + std::to_string(tick.mission_state);
  if (tick.estimate_new) {
    line += tick.estimate_valid ? " est 1" : " est 0";
    Append(&line, {tick.p_SO.x(), tick.p_SO.y(), tick.p_SO.z(), tick.p_SB.x(), tick.p_SB.y(),
                   tick.p_SB.z()});
  }
  return line + "\n";
}

bool FlightRecordReader::ReadConfig(const std::string& key, const std::string& value,
                                    std::string* error) {
  ConfigReader reader{key, value};
  ForEachConfigField(&config_, &reader);
  if (!reader.found) {
    *error = "unknown config key '" + key + "'";
    return false;
  }
  if (!reader.ok) {
    *error = "config key '" + key + "': cannot read '" + value + "'";
    return false;
  }
  return true;
}

bool FlightRecordReader::ReadLine(const std::string& line, LineKind* kind, std::string* error) {
  ++line_number_;
  const std::string where = "line " + std::to_string(line_number_) + ": ";
  if (!format_seen_) {
    if (line != kFormatLine) {
      *error = where + "not a flight record (expected '" + kFormatLine + "')";
      return false;
    }
    format_seen_ = true;
    *kind = LineKind::kHeader;
    return true;
  }
  const std::vector<std::string> words = Words(line);
  if (words.empty()) {
    *error = where + "empty line";
    return false;
  }
  if (words[0] == "config") {
    *kind = LineKind::kHeader;
    const size_t key_end = line.find(' ', 7);
    if (words.size() < 3 || key_end == std::string::npos) {
      *error = where + "config needs a key and a value";
      return false;
    }
    const bool ok = ReadConfig(words[1], line.substr(key_end + 1), error);
    if (!ok) *error = where + *error;
    return ok;
  }
  if (words[0] == "setup") {
    *kind = LineKind::kHeader;
    double yaw = 0.0;
    Eigen::Vector3d& p = setup_.p_WO_approach_target;
    if (words.size() != 5 || !ParseDouble(words[1], &p.x()) || !ParseDouble(words[2], &p.y()) ||
        !ParseDouble(words[3], &p.z()) || (words[4] != "none" && !ParseDouble(words[4], &yaw))) {
      *error = where + "setup needs x y z and a yaw or none";
      return false;
    }
    setup_.approach_yaw_rad.reset();
    if (words[4] != "none") setup_.approach_yaw_rad = yaw;
    return true;
  }
  if (words[0] != "tick" || words.size() < 3) {
    *error = where + "expected config, setup or tick";
    return false;
  }
  *kind = LineKind::kTick;
  FlightRecordTick& tick = tick_;
  tick.fresh = SensorFlags();
  tick.estimate_new = false;
  int64_t number = 0;
  if (!ParseInt64(words[1], &number) || (words[2] != "0" && words[2] != "1")) {
    *error = where + "tick needs a tick number and a link state 0 or 1";
    return false;
  }
  tick.tick = number;
  tick.mocap_link_up = words[2] == "1";
  WordCursor in(words, 3);
  while (!in.AtEnd() && in.Peek() != "out") {
    const std::string stream = in.Peek();
    in.Skip();
    if (!ReadStream(stream, &in, &tick)) {
      *error = where + "stream '" + stream + "' is unknown or short of numbers";
      return false;
    }
  }
  if (in.AtEnd()) {
    *error = where + "tick line without 'out'";
    return false;
  }
  in.Skip();
  int64_t state = 0;
  for (double& thrust : tick.rotor_thrust_n) {
    if (!in.Double(&thrust)) {
      *error = where + "out needs four thrusts and a mission state";
      return false;
    }
  }
  if (!in.Int(&state)) {
    *error = where + "out needs four thrusts and a mission state";
    return false;
  }
  tick.mission_state = static_cast<int>(state);
  if (!in.AtEnd()) {
    int64_t valid = 0;
    if (in.Peek() != "est") {
      *error = where + "unexpected '" + in.Peek() + "' after the mission state";
      return false;
    }
    in.Skip();
    if (!in.Int(&valid) || !in.Vector(&tick.p_SO) || !in.Vector(&tick.p_SB) || !in.AtEnd()) {
      *error = where + "est needs a valid flag and p_SO, p_SB";
      return false;
    }
    tick.estimate_new = true;
    tick.estimate_valid = valid != 0;
  }
  return true;
}

}  // namespace tacsim::onboard
