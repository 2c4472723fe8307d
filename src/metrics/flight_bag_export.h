#pragma once
// Log rows written as a rosbag2 bag in the authors' layout (docs/rosbag.md "Default mapping"):
// the inverse of ReadFlightBag with the default mapping, so a simulated flight (or a real-flight
// CSV) can be fed to ROS 2 tools and replayed from the bag.

#include <string>
#include <vector>

#include "metrics/flight_csv.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {

/// Writes `rows` into the new bag folder `dir` (`storage` sqlite3 or mcap, with metadata.yaml):
/// /trackballX19/position (cumulative mouse metres: O axes back through options.axis_map, counts
/// times options.trackball_m_per_count; /trackballX13/position the same of the second ball, just
/// before it), /joint_state ([d, theta_code = -theta], names linear and
/// revolute) at each joint sample's time, /imu/data (the EE attitude as Rx(theta) Ry(phi), whose
/// gravity angles are phi and theta) at each IMU sample's time, /mocap_pose and /wall_pose
/// stamped as the row's trackball sample, and /planner/in_contact (std_msgs/Bool) at each row.
/// Header stamps are the samples' times, log times the row at which a sample first appears (when
/// the onboard software had it).
/// With `truth`, a simulated run's ground truth goes on topics of its own at each row (the
/// replay never reads them): /tacsim/truth/body_pose (B in W), /tacsim/truth/tcp (the ball tip O
/// in W), /tacsim/truth/wall_pose (the wall: its position, Rz(yaw)) and /tacsim/truth/joint_state
/// (d and theta in the paper's sign, names linear and revolute).
/// @throws rosbag::BagError naming the path when it cannot write.
void WriteFlightBag(const std::vector<LogRow>& rows, const std::string& dir,
                    const FlightCsvOptions& options, bool truth = false,
                    const std::string& storage = "sqlite3");

}  // namespace tacsim::metrics
