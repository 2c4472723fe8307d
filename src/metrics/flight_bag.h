#pragma once
// A real flight recorded as a rosbag2 bag (sqlite3 or MCAP, read by src/rosbag), turned into the
// same samples as the real-flight CSV layout (flight_samples.h): one per trackball message, with
// the latest X13 trackball (optional), joint, EE-IMU, motion-capture and contact message at or before its time
// (zero-order hold, as the onboard node pairs them). Topics, units and conventions come from a
// BagMapping (by default the authors' topics). Times are the stamps as they are, in
// microseconds: since the epoch for a wall-clock recording, from 0 for simulated time.

#include <cstdint>
#include <string>
#include <vector>

#include "metrics/bag_mapping.h"
#include "metrics/flight_csv.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

/// True when `path` is a rosbag2 bag: a folder (with metadata.yaml or *.db3 / *.mcap files), a
/// metadata.yaml, or a file ending in .db3 / .mcap or starting with the SQLite or MCAP magic.
bool IsBagPath(const std::string& path);

struct FlightBag {
  std::vector<LogRow> rows;
  std::string storage_id;
  /// trackball messages before every required stream had delivered a sample (not replayed)
  std::size_t rows_skipped = 0;
};

/// Reads the bag at `path`. options.axis_map is taken from mapping.trackball_axes; the contact
/// comes from mapping.in_contact_topic, else from options.t_contact_s / t_end_s.
/// @throws std::runtime_error (rosbag::BagError included) naming the file and topic: a required
/// role whose topic is missing (naming the role, the topic and the topics the bag has), a topic
/// of another type, a payload that does not decode, a quaternion that is not a rotation.
FlightBag ReadFlightBag(const std::string& path, const BagMapping& mapping,
                        FlightCsvOptions options);

}  // namespace tacsim::metrics
