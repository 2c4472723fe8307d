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

// reads the numbers of one stream from words[*at...]
class WordCursor {
 public:
  WordCursor(const std::vector<std::string>& words, size_t at) : words_(words), at_(at) {}
  bool Double(double* out) { return at_ < words_.size() && ParseDouble(words_[at_++], out); }
  bool Int(int64_t* out) { return at_ < words_.size() && ParseInt64(words_[at_++], out); }
  bool AtEnd() const { return at_ >= words_.size(); }
  const std::string& Peek() const { return words_[at_]; }
  void Skip() { ++at_; }

 private:
  const std::vector<std::string>& words_;
  size_t at_;
};

// Each sample's numbers in the record's order, for the writer and the reader alike: times and
// counts as integers, vectors x y z, quaternions w x y z.
template <typename V>
void Fields(V* v, TrackballSample* s) {
  v->Number(&s->t_us);
  v->Number(&s->counts_x);
  v->Number(&s->counts_z);
}
template <typename V>
void Fields(V* v, JointSample* s) {
  v->Number(&s->t_us);
  v->Number(&s->d_m);
  v->Number(&s->d_vel_mps);
  v->Number(&s->theta_rad);
  v->Number(&s->theta_vel_radps);
}
template <typename V>
void Fields(V* v, AttitudeSample* s) {
  v->Number(&s->t_us);
  v->Rotation(&s->q_WI);
  v->Number(&s->phi_rad);
  v->Number(&s->theta_rad);
}
template <typename V>
void Fields(V* v, ImuSample* s) {
  v->Number(&s->t_us);
  v->Vector(&s->gyro_radps);
  v->Vector(&s->accel_mps2);
}
template <typename V>
void Fields(V* v, MocapSample* s) {
  v->Number(&s->t_us);
  v->Vector(&s->p_W);
  v->Rotation(&s->q_W);
}

// The streams of a tick line, in their order: the stream's word, its freshness flag and its
// samples (the trackball stream carries both balls, fresh together).
template <typename Each>
void ForEachStream(SensorReadings* s, SensorFlags* f, Each each) {
  each("tb", &f->trackball[0], [s](auto* v) {
    Fields(v, &s->trackball[0]);
    Fields(v, &s->trackball[1]);
  });
  each("joints", &f->joints, [s](auto* v) { Fields(v, &s->joints); });
  each("ee", &f->ee_attitude, [s](auto* v) { Fields(v, &s->ee_attitude); });
  each("bimu", &f->body_imu, [s](auto* v) { Fields(v, &s->body_imu); });
  each("batt", &f->body_attitude, [s](auto* v) { Fields(v, &s->body_attitude); });
  each("mocap", &f->mocap_body, [s](auto* v) { Fields(v, &s->mocap_body); });
}

struct SampleWriter {
  std::string* line;
  void Number(const int64_t* value) { *line += " " + tacsim::onboard::Number(*value); }
  void Number(const double* value) { *line += " " + tacsim::onboard::Number(*value); }
  void Vector(const Eigen::Vector3d* v) { Append(line, {v->x(), v->y(), v->z()}); }
  void Rotation(const Eigen::Quaterniond* q) { Append(line, *q); }
};

struct SampleReader {
  WordCursor* in;
  bool ok = true;
  void Number(int64_t* value) { ok = ok && in->Int(value); }
  void Number(double* value) { ok = ok && in->Double(value); }
  void Vector(Eigen::Vector3d* v) {
    Number(&v->x());
    Number(&v->y());
    Number(&v->z());
  }
  void Rotation(Eigen::Quaterniond* q) {
    double w = 0, x = 0, y = 0, z = 0;
    Number(&w);
    Number(&x);
    Number(&y);
    Number(&z);
    if (ok) *q = Eigen::Quaterniond(w, x, y, z);
  }
};

// the estimate after "est": its valid flag, p_SO and p_SB, and nothing after them
bool ReadEstimate(WordCursor* in, FlightRecordTick* tick) {
  int64_t valid = 0;
  SampleReader estimate{in};
  estimate.Number(&valid);
  estimate.Vector(&tick->p_SO);
  estimate.Vector(&tick->p_SB);
  if (!estimate.ok || !in->AtEnd()) return false;
  tick->estimate_new = true;
  tick->estimate_valid = valid != 0;
  return true;
}

bool ReadStream(const std::string& stream, WordCursor* in, FlightRecordTick* tick) {
  bool known = false;
  bool ok = false;
  ForEachStream(&tick->latest, &tick->fresh, [&](const char* name, bool* fresh, auto fields) {
    if (known || stream != name) return;
    known = true;
    *fresh = true;
    SampleReader reader{in};
    fields(&reader);
    ok = reader.ok;
  });
  tick->fresh.trackball[1] = tick->fresh.trackball[0];
  return known && ok;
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
  std::string line =
      "tick " + Number(static_cast<int64_t>(tick.tick)) + (tick.mocap_link_up ? " 1" : " 0");
  FlightRecordTick copy = tick;  // the stream list takes non-const pointers
  ForEachStream(&copy.latest, &copy.fresh, [&](const char* name, const bool* fresh, auto fields) {
    if (!*fresh) return;
    line += std::string(" ") + name;
    SampleWriter writer{&line};
    fields(&writer);
  });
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
  if (in.AtEnd()) return true;
  if (in.Peek() != "est") {
    *error = where + "unexpected '" + in.Peek() + "' after the mission state";
    return false;
  }
  in.Skip();
  if (!ReadEstimate(&in, &tick)) {
    *error = where + "est needs a valid flag and p_SO, p_SB";
    return false;
  }
  return true;
}

}  // namespace tacsim::onboard
