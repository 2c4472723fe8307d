#include "metrics/run_log.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tacsim::metrics {
namespace {

// one place lists every column with its accessor, so writer and reader cannot disagree
template <typename Row, typename F>
void VisitColumns(Row& r, F&& f) {
  f("t_s", r.t_us, 1e-6);
  f("mission_state", r.mission_state);
  f("true_p_WB_x", r.p_WB.x()), f("true_p_WB_y", r.p_WB.y()), f("true_p_WB_z", r.p_WB.z());
  f("true_q_WB_w", r.q_WB.w()), f("true_q_WB_x", r.q_WB.x()), f("true_q_WB_y", r.q_WB.y()),
      f("true_q_WB_z", r.q_WB.z());
  f("true_p_WO_x", r.p_WO.x()), f("true_p_WO_y", r.p_WO.y()), f("true_p_WO_z", r.p_WO.z());
  f("true_d_m", r.d_m), f("true_theta_rad", r.theta_rad);
  f("true_p_W_wall_x", r.p_W_wall.x()), f("true_p_W_wall_y", r.p_W_wall.y()),
      f("true_p_W_wall_z", r.p_W_wall.z()), f("true_yaw_W_wall_rad", r.yaw_W_wall_rad);
  f("normal_force_x19_n", r.normal_force_n[0]), f("normal_force_x13_n", r.normal_force_n[1]);
  f("slip_speed_x19_mps", r.slip_speed_mps);
  f("contact_x19", r.ball_contact[0]), f("contact_x13", r.ball_contact[1]);
  f("tb_t_s", r.tb_t_us, 1e-6);
  f("tb_counts_x", r.tb_counts_x), f("tb_counts_z", r.tb_counts_z);
  f("tb2_counts_x", r.tb2_counts_x), f("tb2_counts_z", r.tb2_counts_z);
  f("joint_t_s", r.joint_t_us, 1e-6);
  f("joint_d_m", r.joint_d_m), f("joint_d_vel_mps", r.joint_d_vel_mps);
  f("joint_theta_rad", r.joint_theta_rad), f("joint_theta_vel_radps", r.joint_theta_vel_radps);
  f("imu_t_s", r.imu_t_us, 1e-6);
  f("phi_imu_rad", r.phi_imu_rad), f("theta_imu_rad", r.theta_imu_rad);
  f("mocap_p_WB_x", r.mocap_p_WB.x()), f("mocap_p_WB_y", r.mocap_p_WB.y()),
      f("mocap_p_WB_z", r.mocap_p_WB.z());
  f("mocap_q_WB_w", r.mocap_q_WB.w()), f("mocap_q_WB_x", r.mocap_q_WB.x()),
      f("mocap_q_WB_y", r.mocap_q_WB.y()), f("mocap_q_WB_z", r.mocap_q_WB.z());
  f("mocap_p_W_wall_x", r.mocap_p_W_wall.x()), f("mocap_p_W_wall_y", r.mocap_p_W_wall.y()),
      f("mocap_p_W_wall_z", r.mocap_p_W_wall.z());
  f("mocap_q_W_wall_w", r.mocap_q_W_wall.w()), f("mocap_q_W_wall_x", r.mocap_q_W_wall.x()),
      f("mocap_q_W_wall_y", r.mocap_q_W_wall.y()), f("mocap_q_W_wall_z", r.mocap_q_W_wall.z());
  f("est_valid", r.est_valid);
  f("est_p_SO_x", r.p_SO_est.x()), f("est_p_SO_y", r.p_SO_est.y()), f("est_p_SO_z", r.p_SO_est.z());
  f("est_p_SB_x", r.p_SB_est.x()), f("est_p_SB_y", r.p_SB_est.y()), f("est_p_SB_z", r.p_SB_est.z());
  f("est_gamma_SB_rad", r.gamma_SB_est_rad);
  f("des_p_WB_x", r.p_WB_des.x()), f("des_p_WB_y", r.p_WB_des.y()), f("des_p_WB_z", r.p_WB_des.z());
  f("des_yaw_rad", r.yaw_des_rad), f("pid_offset_m", r.pid_offset_m);
  f("in_contact", r.in_contact), f("aligned", r.aligned),
      f("trajectory_active", r.trajectory_active);
  f("fault_flags", r.fault_flags);
  // appended later (kLogColumnsAddedForSlip): keep them last
  f("true_slip_x19_m", r.true_slip_m[0]), f("true_slip_x13_m", r.true_slip_m[1]);
  f("est_slip", r.est_slip);
  // appended later (kLogColumnsAddedForFeedback): keep them last
  f("fb_p_SB_x", r.p_SB_feedback.x()), f("fb_p_SB_y", r.p_SB_feedback.y()),
      f("fb_p_SB_z", r.p_SB_feedback.z()), f("fb_tactile", r.feedback_tactile);
  f("des_p_SO_x", r.p_SO_des.x()), f("des_p_SO_z", r.p_SO_des.z());
}

struct NameCollector {
  std::vector<std::string>* names;
  template <typename T>
  void operator()(const char* name, T&, double = 1.0) {
    names->push_back(name);
  }
};

struct Writer {
  char* buffer = nullptr;
  size_t size = 0;
  size_t used = 0;
  bool first = true;
  void Put(const char* text) {
    const size_t n = std::strlen(text);
    if (!first) buffer[used++] = ',';
    first = false;
    std::memcpy(buffer + used, text, n);
    used += n;
  }
  void operator()(const char*, const double& v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.17g", v);
    Put(text);
  }
  void operator()(const char*, const int64_t& v, double scale) {
    // times: exact microseconds written as seconds with 6 decimals
    char text[32];
    if (scale == 1e-6) {
      // sign, then the magnitude: "-0.291231", not "0.-291231" (a replayed real flight can hold
      // negative times)
      const unsigned long long magnitude =
          v < 0 ? 0ull - static_cast<unsigned long long>(v) : static_cast<unsigned long long>(v);
      std::snprintf(text, sizeof(text), "%s%llu.%06llu", v < 0 ? "-" : "", magnitude / 1000000,
                    magnitude % 1000000);
    } else {
      std::snprintf(text, sizeof(text), "%lld", static_cast<long long>(v));
    }
    Put(text);
  }
  void operator()(const char*, const int64_t& v) { (*this)("", v, 1.0); }
  void operator()(const char*, const int& v) { (*this)("", static_cast<int64_t>(v), 1.0); }
  void operator()(const char*, const uint32_t& v) { (*this)("", static_cast<int64_t>(v), 1.0); }
  void operator()(const char*, const bool& v) { Put(v ? "1" : "0"); }
};

// kMaxLogInteger as an integer (the double comparison cannot tell 2^53 + 1 from 2^53)
constexpr int64_t kMaxLogMicros = int64_t{1} << 53;

// "[+-]DIGITS[.DIGITS]" with at most 10 whole and 6 fraction digits, exactly in microseconds;
// false for any other form
bool ParseExactMicros(const std::string& text, int64_t* micros) {
  size_t i = 0;
  const bool negative = !text.empty() && text[0] == '-';
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) ++i;
  int64_t whole = 0;
  int whole_digits = 0;
  for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
    whole = whole * 10 + (text[i] - '0');
    if (++whole_digits > 10) return false;
  }
  if (whole_digits == 0) return false;
  int64_t fraction = 0;
  int fraction_digits = 0;
  if (i < text.size() && text[i] == '.') {
    for (++i; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
      fraction = fraction * 10 + (text[i] - '0');
      if (++fraction_digits > 6) return false;
    }
  }
  if (i != text.size()) return false;
  for (int k = fraction_digits; k < 6; ++k) fraction *= 10;
  const int64_t magnitude = whole * 1000000 + fraction;
  *micros = negative ? -magnitude : magnitude;
  return true;
}

struct Reader {
  const std::vector<std::string>* fields = nullptr;
  size_t index = 0;
  std::string error;
  const std::string& Next(const char* name) {
    static const std::string empty;
    if (index >= fields->size()) {
      if (error.empty()) error = std::string("missing column ") + name;
      return empty;
    }
    return (*fields)[index++];
  }
  double Parse(const char* name) {
    const std::string& text = Next(name);
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    // the whole field (a NUL inside it is not the end)
    if (text.empty() || end != text.c_str() + text.size()) {
      if (error.empty()) error = std::string("column ") + name + ": not a number '" + text + "'";
    }
    return value;
  }
  // an integer column (times rounded from seconds, other columns as before: int64 rounded, the
  // rest truncated); casting a value outside the type, or NaN, would be undefined behaviour
  template <typename Int>
  Int ParseInteger(const char* name, double scale, bool round) {
    const double value = Parse(name) / scale;
    // std::round is exact; value + 0.5 is not above 2^52 (it rounds to an even double)
    const double cast = round ? std::round(value) : value;
    // [min, 2^digits) and |v| <= 2^53: all bounds are exact in a double
    const double min =
        std::max(static_cast<double>(std::numeric_limits<Int>::min()), -kMaxLogInteger);
    const double end = std::ldexp(1.0, std::numeric_limits<Int>::digits);
    if (!(cast >= min && cast < end && cast <= kMaxLogInteger)) {
      if (error.empty()) {
        error =
            std::string("column ") + name + ": integer out of range '" + (*fields)[index - 1] + "'";
      }
      return 0;
    }
    return static_cast<Int>(cast);
  }
  void operator()(const char* name, double& v) { v = Parse(name); }
  // times: "[-]S.UUUUUU" as the writer puts it is read digit by digit, since a double holds
  // microseconds exactly only up to ~2^31 s; any other number form goes through strtod
  void operator()(const char* name, int64_t& v, double scale) {
    if (scale == 1e-6 && index < fields->size() && ParseExactMicros((*fields)[index], &v)) {
      ++index;
      if ((v > kMaxLogMicros || v < -kMaxLogMicros) && error.empty()) {
        error =
            std::string("column ") + name + ": integer out of range '" + (*fields)[index - 1] + "'";
      }
      return;
    }
    v = ParseInteger<int64_t>(name, scale, true);
  }
  void operator()(const char* name, int64_t& v) { (*this)(name, v, 1.0); }
  void operator()(const char* name, int& v) { v = ParseInteger<int>(name, 1.0, false); }
  void operator()(const char* name, uint32_t& v) { v = ParseInteger<uint32_t>(name, 1.0, false); }
  void operator()(const char* name, bool& v) { v = Parse(name) != 0.0; }
};

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

const std::vector<std::string>& LogColumns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> result;
    LogRow row;
    VisitColumns(row, NameCollector{&result});
    return result;
  }();
  return names;
}

bool IsLogHeader(const std::vector<std::string>& header) {
  const auto& names = LogColumns();
  if (header == names) return true;
  for (const size_t missing :
       {kLogColumnsAddedForFeedback, kLogColumnsAddedForFeedback + kLogColumnsAddedForSlip}) {
    if (header.size() + missing == names.size() &&
        std::equal(header.begin(), header.end(), names.begin())) {
      return true;
    }
  }
  return false;
}

void WriteLogCsv(const std::vector<LogRow>& rows, const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    throw std::runtime_error(path + ": cannot write log: " + std::strerror(errno));
  }
  const auto& names = LogColumns();
  for (size_t i = 0; i < names.size(); ++i) {
    std::fputs(names[i].c_str(), file);
    std::fputc(i + 1 < names.size() ? ',' : '\n', file);
  }
  std::vector<char> buffer(names.size() * 32 + 16);
  for (const LogRow& row : rows) {
    Writer writer;
    writer.buffer = buffer.data();
    writer.size = buffer.size();
    VisitColumns(row, writer);
    buffer[writer.used++] = '\n';
    std::fwrite(buffer.data(), 1, writer.used, file);
  }
  // a full disk shows up at the latest when the buffer is flushed; keep errno's reason
  errno = 0;
  const bool flushed = std::fflush(file) == 0 && !std::ferror(file);
  int reason = errno;
  const bool closed = std::fclose(file) == 0;
  if (!closed && reason == 0) reason = errno;
  if (!flushed || !closed) {
    throw std::runtime_error(path +
                             ": cannot write log: " + std::strerror(reason != 0 ? reason : EIO));
  }
}

std::vector<LogRow> ReadLogCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open log");
  return ParseLogCsv(in, path);
}

std::vector<LogRow> ParseLogCsv(std::istream& in, const std::string& path) {
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ":1: empty log");
  const std::vector<std::string> header = SplitCsv(line);
  if (!IsLogHeader(header)) {
    throw std::runtime_error(path + ":1: not a tacsim log.csv header (columns differ)");
  }
  // an older log without the appended columns: they read as zero (no slip truth or flag, no
  // feedback record)
  const size_t missing_columns = LogColumns().size() - header.size();
  std::vector<LogRow> rows;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    std::vector<std::string> fields = SplitCsv(line);
    if (missing_columns > 0 && fields.size() == header.size()) {
      fields.insert(fields.end(), missing_columns, "0");
    }
    Reader reader;
    reader.fields = &fields;
    LogRow row;
    VisitColumns(row, reader);
    if (reader.error.empty() && reader.index != fields.size()) reader.error = "too many columns";
    if (!reader.error.empty()) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " + reader.error);
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace tacsim::metrics
