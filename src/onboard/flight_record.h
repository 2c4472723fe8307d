#pragma once
// A flight record: the flight stack's configuration, its mission setup and, tick by tick, every
// sample it was handed and what it answered (rotor thrusts, estimates, mission state), as text.
// The simulator writes one (`tacsim run --flight-record`); a program that links only the
// installed stack reads it back and drives its own FlightStack with the recorded samples, which
// must then answer the same bit for bit (tests/package/consumer/flight_replay.cc).
//
// Text, one item a line:
//   tacsim-flight-record 1
//   config <key> <value>          every FlightStackConfig field (params by their Serialize lists)
//   setup <x> <y> <z> <yaw|none>  the armed mission setup
//   tick <tick> <link 0|1> [<stream> <fields>...] out <4 thrusts> <mission state> [est ...]
// A tick line is written for each tick at which a sample arrived, the motion-capture link changed
// or the thrusts changed; at the ticks in between the stack was stepped with nothing new. Numbers
// are written with 17 significant digits, so reading them back gives the same bits. Only the
// streams flagged new appear on a tick line (tb, joints, ee, bimu, batt, mocap).
// No file I/O here: the caller reads and writes the lines.

#include <string>

#include "onboard/flight_stack.h"

namespace tacsim::onboard {

/// What one recorded tick holds.
struct FlightRecordTick {
  Tick tick = 0;
  bool mocap_link_up = true;
  SensorFlags fresh;
  SensorReadings latest;  ///< only the streams flagged in `fresh` are read from the line
  std::array<double, 4> rotor_thrust_n{0.0, 0.0, 0.0, 0.0};
  int mission_state = 0;  ///< control::MissionState as an int
  bool estimate_new = false;
  bool estimate_valid = false;
  Eigen::Vector3d p_SO = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_SB = Eigen::Vector3d::Zero();
};

/// The record's header lines (format line, config, setup), each ending in '\n'.
std::string FormatFlightRecordHeader(const FlightStackConfig& config,
                                     const control::MissionSetup& setup);

/// One tick line (ending in '\n'): the streams flagged new with their samples, and the answer.
std::string FormatFlightRecordTick(const FlightRecordTick& tick);

/// Reads a record line by line. Header lines fill config() and setup(); a tick line fills the
/// tick (the samples of the streams it does not list keep their previous values, as the stack saw
/// them). Returns false with a message naming the line number and what is wrong.
class FlightRecordReader {
 public:
  enum class LineKind { kHeader, kTick };

  bool ReadLine(const std::string& line, LineKind* kind, std::string* error);

  const FlightStackConfig& config() const { return config_; }
  const control::MissionSetup& setup() const { return setup_; }
  /// The last tick line read.
  const FlightRecordTick& tick() const { return tick_; }

 private:
  bool ReadConfig(const std::string& key, const std::string& value, std::string* error);

  int line_number_ = 0;
  bool format_seen_ = false;
  FlightStackConfig config_;
  control::MissionSetup setup_;
  FlightRecordTick tick_;
};

}  // namespace tacsim::onboard
