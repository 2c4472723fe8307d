#include "metrics/flight_csv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "metrics/flight_samples.h"

namespace tacsim::metrics {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    // tolerate spaces and a CR from other tools
    const size_t a = field.find_first_not_of(" \t\r");
    const size_t b = field.find_last_not_of(" \t\r");
    fields.push_back(a == std::string::npos ? std::string() : field.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

class Table {
 public:
  Table(const std::string& path, const std::vector<std::string>& header) : path_(path) {
    for (size_t i = 0; i < header.size(); ++i) index_[header[i]] = i;
  }
  bool Has(const std::string& name) const { return index_.count(name) > 0; }
  void Require(const std::string& name) const {
    if (!Has(name)) throw std::runtime_error(path_ + ":1: missing column '" + name + "'");
  }
  double Get(const std::vector<std::string>& fields, const std::string& name, int line) const {
    const size_t i = index_.at(name);
    const std::string text = i < fields.size() ? fields[i] : std::string();
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(value)) {
      throw std::runtime_error(path_ + ":" + std::to_string(line) + ": column " + name +
                               ": not a number '" + text + "'");
    }
    return value;
  }
  // `value` of column `name` rounded to an integer (microseconds, counts), within
  // +-kMaxLogInteger so that later differences cannot overflow
  int64_t Integer(double value, const std::string& name, int line) const {
    if (!(std::abs(value) <= kMaxLogInteger)) {
      throw std::runtime_error(path_ + ":" + std::to_string(line) + ": column " + name +
                               ": out of range");
    }
    return std::llround(value);
  }

 private:
  std::string path_;
  std::map<std::string, size_t> index_;
};

Eigen::Quaterniond Quaternion(const Table& table, const std::vector<std::string>& fields,
                              const std::string& prefix, int line, const std::string& path) {
  Eigen::Quaterniond q(
      table.Get(fields, prefix + "qw", line), table.Get(fields, prefix + "qx", line),
      table.Get(fields, prefix + "qy", line), table.Get(fields, prefix + "qz", line));
  if (!(q.norm() > 0.5)) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": quaternion " + prefix +
                             "q* is not a rotation (norm " + std::to_string(q.norm()) + ")");
  }
  return q.normalized();
}

}  // namespace

TrackballAxisMap ParseTrackballAxisMap(const std::string& text) {
  TrackballAxisMap map;
  bool have_x = false, have_z = false;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq + 1 >= item.size()) {
      throw std::invalid_argument("trackball axis map '" + text + "': expected x=+Y,z=+X");
    }
    const std::string target = item.substr(0, eq);
    std::string source = item.substr(eq + 1);
    int sign = 1;
    if (source[0] == '+' || source[0] == '-') {
      sign = source[0] == '-' ? -1 : 1;
      source = source.substr(1);
    }
    if (source != "X" && source != "Y") {
      throw std::invalid_argument("trackball axis map '" + text + "': source must be X or Y");
    }
    const int axis = source == "X" ? 0 : 1;
    if (target == "x") {
      map.x_source = axis;
      map.x_sign = sign;
      have_x = true;
    } else if (target == "z") {
      map.z_source = axis;
      map.z_sign = sign;
      have_z = true;
    } else {
      throw std::invalid_argument("trackball axis map '" + text + "': target must be x or z");
    }
  }
  if (!have_x || !have_z || map.x_source == map.z_source) {
    throw std::invalid_argument("trackball axis map '" + text +
                                "': give x and z, each from a different mouse axis");
  }
  return map;
}

bool IsFlightCsvHeader(const std::vector<std::string>& header) {
  bool has_t = false, has_theta = false;
  for (const std::string& name : header) {
    has_t = has_t || name == "t_s";
    has_theta = has_theta || name == "joint_theta_code_rad";
  }
  return has_t && has_theta;
}

std::vector<std::string> ReadCsvHeader(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open log");
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw std::runtime_error(path + ":1: empty log");
  return Split(line);
}

std::vector<LogRow> ReadFlightCsv(const std::string& path, const FlightCsvOptions& options) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open log");
  return ParseFlightCsv(in, path, options);
}

namespace {

// which optional columns a flight log has
struct FlightColumns {
  bool metres = false;       ///< trackball as cumulative metres, else as counts
  bool has_contact = false;  ///< an in_contact column, else the contact comes from the options
  bool has_x13 = false;      ///< the optional X13 trackball columns (tb2_mouse_*)
  bool x13_metres = false;
};

// true for metres, false for counts of the trackball columns PREFIX_{x,y}_{m,counts}; throws
// when both or (unless optional) neither are there
bool TrackballInMetres(const Table& table, const std::string& path, const std::string& prefix,
                       bool optional, bool* present) {
  const bool metres = table.Has(prefix + "_x_m") && table.Has(prefix + "_y_m");
  const bool counts = table.Has(prefix + "_x_counts") && table.Has(prefix + "_y_counts");
  *present = metres || counts;
  if ((metres && counts) || (!optional && !metres && !counts)) {
    throw std::runtime_error(path + ":1: give the trackball as " + prefix + "_x_m," + prefix +
                             "_y_m (cumulative metres) or " + prefix + "_x_counts," + prefix +
                             "_y_counts, not both" + (optional ? "" : " or neither"));
  }
  return metres;
}

// the required columns are there and the trackball and contact columns are unambiguous
FlightColumns CheckFlightColumns(const Table& table, const std::string& path,
                                 const FlightCsvOptions& options) {
  for (const char* name : {"t_s",      "joint_d_m", "joint_theta_code_rad",
                           "imu_qw",   "imu_qx",    "imu_qy",
                           "imu_qz",   "body_x_m",  "body_y_m",
                           "body_z_m", "body_qw",   "body_qx",
                           "body_qy",  "body_qz",   "wall_x_m",
                           "wall_y_m", "wall_z_m",  "wall_qw",
                           "wall_qx",  "wall_qy",   "wall_qz"}) {
    table.Require(name);
  }
  FlightColumns columns;
  bool present = false;
  columns.metres = TrackballInMetres(table, path, "tb_mouse", /*optional=*/false, &present);
  columns.x13_metres = TrackballInMetres(table, path, "tb2_mouse", /*optional=*/true, &present);
  columns.has_x13 = present;
  columns.has_contact = table.Has("in_contact");
  if (!columns.has_contact && options.t_contact_s < 0.0) {
    throw std::runtime_error(path +
                             ":1: no in_contact column: give the contact time (--t-contact)");
  }
  if (!(options.trackball_m_per_count > 0.0) || !(options.trackball_x13_m_per_count > 0.0)) {
    throw std::invalid_argument("trackball metres per count must be > 0");
  }
  return columns;
}

// a trackball: the cumulative mouse axes of the columns PREFIX_{x,y}_{m,counts} in counts
void ReadTrackball(const Table& table, const std::vector<std::string>& f, int line_number,
                   const std::string& prefix, bool metres, double m_per_count,
                   std::int64_t mouse[2]) {
  const char* axes[2] = {"_x", "_y"};
  for (int i = 0; i < 2; ++i) {
    const std::string column = prefix + axes[i] + (metres ? "_m" : "_counts");
    const double value = table.Get(f, column, line_number);
    mouse[i] = table.Integer(metres ? value / m_per_count : value, column, line_number);
  }
}

// the joints and the EE IMU, as published
void ReadJointsAndImu(const Table& table, const std::vector<std::string>& f, int line_number,
                      const std::string& path, FlightSample* sample) {
  sample->joint_t_us =
      table.Has("joint_t_s")
          ? table.Integer(table.Get(f, "joint_t_s", line_number) * 1e6, "joint_t_s", line_number)
          : sample->t_us;
  sample->joint_d_m = table.Get(f, "joint_d_m", line_number);
  sample->joint_theta_code_rad = table.Get(f, "joint_theta_code_rad", line_number);
  sample->imu_t_us =
      table.Has("imu_t_s")
          ? table.Integer(table.Get(f, "imu_t_s", line_number) * 1e6, "imu_t_s", line_number)
          : sample->t_us;
  sample->imu_q_WI = Quaternion(table, f, "imu_", line_number, path);
}

// motion capture: the body and the wall rigid bodies
void ReadMocap(const Table& table, const std::vector<std::string>& f, int line_number,
               const std::string& path, FlightSample* sample) {
  sample->body_p = {table.Get(f, "body_x_m", line_number), table.Get(f, "body_y_m", line_number),
                    table.Get(f, "body_z_m", line_number)};
  sample->body_q = Quaternion(table, f, "body_", line_number, path);
  sample->wall_p = {table.Get(f, "wall_x_m", line_number), table.Get(f, "wall_y_m", line_number),
                    table.Get(f, "wall_z_m", line_number)};
  sample->wall_q = Quaternion(table, f, "wall_", line_number, path);
}

}  // namespace

std::vector<LogRow> ParseFlightCsv(std::istream& in, const std::string& path,
                                   const FlightCsvOptions& options) {
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ":1: empty log");
  const Table table(path, Split(line));
  const FlightColumns columns = CheckFlightColumns(table, path, options);

  std::vector<FlightSample> samples;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = Split(line);
    FlightSample sample;
    sample.t_us = table.Integer(table.Get(f, "t_s", line_number) * 1e6, "t_s", line_number);
    if (!samples.empty() && sample.t_us < samples.back().t_us) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": t_s goes backwards");
    }
    ReadTrackball(table, f, line_number, "tb_mouse", columns.metres, options.trackball_m_per_count,
                  sample.mouse_counts);
    if (columns.has_x13) {
      ReadTrackball(table, f, line_number, "tb2_mouse", columns.x13_metres,
                    options.trackball_x13_m_per_count, sample.mouse2_counts);
    }
    ReadJointsAndImu(table, f, line_number, path, &sample);
    ReadMocap(table, f, line_number, path, &sample);
    if (columns.has_contact) sample.in_contact = table.Get(f, "in_contact", line_number) != 0.0;
    samples.push_back(sample);
  }
  if (samples.empty()) throw std::runtime_error(path + ": no data rows");
  return FlightSamplesToLogRows(samples, options);
}

}  // namespace tacsim::metrics
