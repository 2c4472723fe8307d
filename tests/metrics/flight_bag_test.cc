// The rosbag2 flight reader against the real-flight CSV reader: one synthetic flight written both
// as the CSV layout (the established path) and as a bag in the authors' layout (streams at their
// own rates and stamps) reads to the same log rows and replays to the same estimate bit for bit;
// a missing role names the role, the topic and the topics there are; a topic of another type
// names the file and the topic; a mapping's units and quaternion order are applied.

#include "metrics/flight_bag.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/rotation.h"
#include "flight_layout_csv.h"
#include "metrics/flight_bag_export.h"
#include "metrics/replay.h"
#include "rosbag/message_encoders.h"
#include "rosbag/sqlite_writer.h"
#include "synthetic_log.h"

namespace tacsim::metrics {
namespace {
namespace fs = std::filesystem;
using test::kDeg;
using test::kK0;

// per process: ctest runs each case (both storages) as its own process, side by side
std::string TempPath(const std::string& name) {
  const fs::path path =
      fs::temp_directory_path() / ("tacsim_flight_bag_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(path);
  return path.string();
}

// a line flight whose joints (25 Hz) and EE IMU (stamped 4 ms before each row) vary, so the bag's
// zero-order hold has to pick the right sample of each stream
std::vector<LogRow> SyntheticFlight() {
  const std::vector<Eigen::Vector2d> path = test::Line(0.6, 0.1, 15.0);
  test::SyntheticOptions o;
  o.theta_rad = 2.0 * kDeg;
  o.phi_imu_rad = 3.0 * kDeg;
  std::vector<LogRow> rows = test::MakeLog(path, path, o);
  test::WriteCounts(path, kK0, o.phi_imu_rad, o.pre_contact_rows, &rows);
  for (LogRow& r : rows) {
    r.joint_t_us = r.t_us / 40000 * 40000;
    const double tj = 1e-6 * static_cast<double>(r.joint_t_us);
    r.joint_theta_rad = o.theta_rad + 0.01 * std::sin(tj);
    r.joint_d_m = -0.003 - 0.0005 * std::cos(tj);
    r.imu_t_us = r.t_us - 4000;
    r.phi_imu_rad = o.phi_imu_rad + 0.002 * std::sin(3.0 * r.t_us * 1e-6);
    r.theta_imu_rad = 0.01;
  }
  return rows;
}

bool Same(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

void ExpectSameRows(const std::vector<LogRow>& a, const std::vector<LogRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    EXPECT_EQ(a[i].t_us, b[i].t_us);
    EXPECT_EQ(a[i].tb_counts_x, b[i].tb_counts_x);
    EXPECT_EQ(a[i].tb_counts_z, b[i].tb_counts_z);
    EXPECT_EQ(a[i].tb2_counts_x, b[i].tb2_counts_x);
    EXPECT_EQ(a[i].tb2_counts_z, b[i].tb2_counts_z);
    EXPECT_EQ(a[i].joint_t_us, b[i].joint_t_us);
    EXPECT_TRUE(Same(a[i].joint_d_m, b[i].joint_d_m));
    EXPECT_TRUE(Same(a[i].joint_theta_rad, b[i].joint_theta_rad));
    EXPECT_EQ(a[i].imu_t_us, b[i].imu_t_us);
    EXPECT_TRUE(Same(a[i].phi_imu_rad, b[i].phi_imu_rad));
    EXPECT_TRUE(Same(a[i].theta_imu_rad, b[i].theta_imu_rad));
    EXPECT_EQ(a[i].mocap_p_WB, b[i].mocap_p_WB);
    EXPECT_TRUE(a[i].mocap_q_WB.coeffs() == b[i].mocap_q_WB.coeffs());
    EXPECT_EQ(a[i].mocap_p_W_wall, b[i].mocap_p_W_wall);
    EXPECT_TRUE(a[i].mocap_q_W_wall.coeffs() == b[i].mocap_q_W_wall.coeffs());
    EXPECT_EQ(a[i].p_WO, b[i].p_WO);
    EXPECT_EQ(a[i].in_contact, b[i].in_contact);
  }
}

class FlightBagStorageTest : public ::testing::TestWithParam<const char*> {};

TEST_P(FlightBagStorageTest, BagOfAFlightReadsAsItsCsvAndReplaysToTheSameEstimate) {
  const std::string storage = GetParam();
  const std::vector<LogRow> rows = SyntheticFlight();
  const FlightCsvOptions options;
  const std::vector<LogRow> csv =
      ReadFlightCsv(test::WriteFlightLayoutCsv(rows, TempPath("flight.csv"), kK0), options);
  const std::string bag_dir = TempPath("bag_" + storage);
  WriteFlightBag(rows, bag_dir, options, /*truth=*/true, storage);
  const FlightBag bag = ReadFlightBag(bag_dir, BagMapping{}, options);
  EXPECT_EQ(bag.storage_id, storage);
  EXPECT_EQ(bag.rows_skipped, 0u);
  ExpectSameRows(csv, bag.rows);
  const estimator::EstimatorParams params;
  const std::vector<LogRow> a = ReplayEstimator(csv, params, TransitionsFromLog(csv));
  const std::vector<LogRow> b = ReplayEstimator(bag.rows, params, TransitionsFromLog(bag.rows));
  EXPECT_EQ(CountEstimateDifferences(a, b), 0) << "the bag's estimate is the CSV's, bit for bit";
  EXPECT_GT(a.back().p_SO_est.norm(), 0.5) << "the odometry ran";
  // the single storage file is a bag too
  EXPECT_TRUE(IsBagPath(bag_dir));
  const std::string file = bag_dir + "/" + fs::path(bag_dir).filename().string() + "_0." +
                           (storage == "mcap" ? "mcap" : "db3");
  EXPECT_TRUE(IsBagPath(file));
  EXPECT_EQ(CountEstimateDifferences(ReplayEstimator(ReadFlightBag(file, {}, options).rows, params,
                                                     TransitionsFromLog(bag.rows)),
                                     a),
            0)
      << "the storage file alone";
  const std::string renamed = TempPath("no_extension_" + storage);
  fs::copy_file(file, renamed);
  EXPECT_TRUE(IsBagPath(renamed)) << "recognised by its first bytes";
  EXPECT_FALSE(IsBagPath(TempPath("flight.csv")));
}

INSTANTIATE_TEST_SUITE_P(BothStorages, FlightBagStorageTest, ::testing::Values("sqlite3", "mcap"));

// the message a reader error throws, or "" when it read
std::string ReadError(const std::string& path, const BagMapping& mapping,
                      FlightCsvOptions options = {}) {
  try {
    ReadFlightBag(path, mapping, options);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(FlightBagTest, AMissingRoleNamesTheRoleTheTopicAndTheTopicsThere) {
  const std::string dir = TempPath("trackball_only");
  {
    rosbag::SqliteBagWriter bag(dir);
    bag.AddTopic("/trackballX19/position", rosbag::msg::PointStamped::kType);
    bag.AddTopic("/joint_state", rosbag::msg::JointState::kType);
    rosbag::msg::PointStamped p;
    bag.Write("/trackballX19/position", 1000, rosbag::msg::EncodePointStamped(p));
    rosbag::msg::JointState js;
    js.position = {0.0, 0.0};
    bag.Write("/joint_state", 1000, rosbag::msg::EncodeJointState(js));
  }
  const std::string what = ReadError(dir, BagMapping{});
  EXPECT_NE(what.find(dir + ": no topic '/imu/data' for the role ee_imu (sensor_msgs/msg/Imu)"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("the bag has: /trackballX19/position (geometry_msgs/msg/PointStamped, 1), "
                      "/joint_state (sensor_msgs/msg/JointState, 1)"),
            std::string::npos)
      << what;

  const std::string full = TempPath("no_contact");
  WriteFlightBag(SyntheticFlight(), full, FlightCsvOptions{});
  BagMapping no_contact;
  no_contact.in_contact_topic = "/contact";
  const std::string contact = ReadError(full, no_contact);
  EXPECT_NE(contact.find("no topic '/contact' for the role in_contact (std_msgs/msg/Bool), or give "
                         "the contact time with --t-contact"),
            std::string::npos)
      << contact;
  FlightCsvOptions window;
  window.t_contact_s = 2.0;
  EXPECT_EQ(ReadError(full, no_contact, window), "") << "the contact time given instead";
}

TEST(FlightBagTest, ATopicOfAnotherTypeNamesTheFileAndTheTopic) {
  const std::string dir = TempPath("wrong_type");
  WriteFlightBag(SyntheticFlight(), dir, FlightCsvOptions{});
  BagMapping mapping;
  mapping.imu_topic = "/mocap_pose";
  const std::string what = ReadError(dir, mapping);
  EXPECT_NE(what.find(fs::path(dir).filename().string() +
                      "_0.db3: topic /mocap_pose: type geometry_msgs/msg/PoseStamped, expected "
                      "sensor_msgs/msg/Imu"),
            std::string::npos)
      << what;
}

TEST(FlightBagTest, MappingUnitsSignsAndQuaternionOrderAreApplied) {
  const std::vector<LogRow> rows = SyntheticFlight();
  const std::string dir = TempPath("mapped");
  WriteFlightBag(rows, dir, FlightCsvOptions{});
  const FlightBag plain = ReadFlightBag(dir, BagMapping{}, FlightCsvOptions{});
  BagMapping mapping;
  mapping.revolute_scale = 2.0;  // e.g. a unit conversion
  mapping.revolute_paper_sign = true;
  mapping.linear_compression_positive = true;
  mapping.body.quaternion_order = QuaternionOrder::kWxyz;
  mapping.wall.position_scale = 1e-3;
  mapping.trackball_axes = "x=-X,z=+Y";
  const FlightBag mapped = ReadFlightBag(dir, mapping, FlightCsvOptions{});
  ASSERT_EQ(mapped.rows.size(), plain.rows.size());
  const LogRow& a = plain.rows.back();
  const LogRow& b = mapped.rows.back();
  EXPECT_DOUBLE_EQ(b.joint_theta_rad, -2.0 * a.joint_theta_rad) << "paper sign, scaled";
  EXPECT_DOUBLE_EQ(b.joint_d_m, -a.joint_d_m) << "compression positive, negated";
  const Eigen::Quaterniond& q = a.mocap_q_WB;
  const Eigen::Quaterniond swapped = Eigen::Quaterniond(q.x(), q.y(), q.z(), q.w()).normalized();
  EXPECT_TRUE(b.mocap_q_WB.isApprox(swapped, 1e-15)) << "x held w, y x, z y, w z";
  EXPECT_TRUE(b.mocap_p_W_wall.isApprox(1e-3 * a.mocap_p_W_wall, 1e-15));
  EXPECT_EQ(b.tb_counts_x, -a.tb_counts_z) << "x_O = -mouse X";
  EXPECT_EQ(b.tb_counts_z, a.tb_counts_x) << "z_O = +mouse Y";
}

// the second (X13) trackball: its own topic in its own metres (pi D13 / N13 per count), read back
// to the same counts with the X19's axis map; without the topic (or with the role unmapped) 0
TEST(FlightBagTest, TheX13TrackballTravelsOnItsOwnTopic) {
  std::vector<LogRow> rows = SyntheticFlight();
  for (LogRow& r : rows) {
    r.tb2_counts_x = r.tb_counts_x * 3 / 4 + 7;
    r.tb2_counts_z = -r.tb_counts_z / 2 - 5;
  }
  FlightCsvOptions options;
  options.trackball_x13_m_per_count = 3.14159265358979323846 * 0.013 / 300.0;
  const std::string dir = TempPath("x13");
  WriteFlightBag(rows, dir, options, /*truth=*/false, "mcap");
  const FlightBag bag = ReadFlightBag(dir, BagMapping{}, options);
  ASSERT_EQ(bag.rows.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(bag.rows[i].tb2_counts_x, rows[i].tb2_counts_x) << "row " << i;
    ASSERT_EQ(bag.rows[i].tb2_counts_z, rows[i].tb2_counts_z) << "row " << i;
  }
  BagMapping without;
  without.trackball_x13_topic.clear();
  EXPECT_EQ(ReadFlightBag(dir, without, options).rows.back().tb2_counts_x, 0);
  EXPECT_NE(rows.back().tb2_counts_x, 0);
  options.trackball_x13_m_per_count *= 2.0;  // read with another ball: half the counts
  EXPECT_EQ(ReadFlightBag(dir, BagMapping{}, options).rows.back().tb2_counts_x,
            std::llround(rows.back().tb2_counts_x / 2.0));
}

}  // namespace
}  // namespace tacsim::metrics
