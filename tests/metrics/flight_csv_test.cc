// The real-flight CSV reader: units, the authors' theta sign (theta_code = -theta_paper), the
// mouse-axis map, the EE-IMU quaternion, the contact window, and errors naming file and line.

#include "metrics/flight_csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/rotation.h"
#include "metrics/replay.h"
#include "synthetic_log.h"

namespace tacsim::metrics {
namespace {

using test::kDeg;
using test::kK0;

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

const char* kHeader =
    "t_s,tb_mouse_x_m,tb_mouse_y_m,joint_d_m,joint_theta_code_rad,imu_qw,imu_qx,imu_qy,imu_qz,"
    "body_x_m,body_y_m,body_z_m,body_qw,body_qx,body_qy,body_qz,wall_x_m,wall_y_m,wall_z_m,"
    "wall_qw,wall_qx,wall_qy,wall_qz,in_contact\n";

std::string Row(double t, double mouse_x_m, double mouse_y_m, double theta_code, double phi,
                int contact) {
  const Eigen::Quaterniond q(Ry(phi));
  char text[512];
  std::snprintf(
      text, sizeof(text),
      "%.3f,%.9g,%.9g,-0.003,%.9g,%.17g,%.17g,%.17g,%.17g,0.3,1.5,1.6,0,0,0,1,0.3,2.0,1.6,"
      "0,0,0,1,%d\n",
      t, mouse_x_m, mouse_y_m, theta_code, q.w(), q.x(), q.y(), q.z(), contact);
  return text;
}

TEST(FlightCsvTest, ConvertsUnitsSignsAndAxes) {
  const std::string path =
      WriteTemp("tacsim_flight.csv", std::string(kHeader) + Row(0.0, 0, 0, 0.05, 0.1, 0) +
                                         Row(0.05, 10 * kK0, -3 * kK0, 0.05, 0.1, 1) +
                                         Row(0.10, 25 * kK0, -7 * kK0, -0.02, 0.1, 1));
  const std::vector<LogRow> rows = ReadFlightCsv(path, FlightCsvOptions{});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].t_us, 50000);
  // default map: x_O = +Y_mouse, z_O = +X_mouse
  EXPECT_EQ(rows[2].tb_counts_x, -7) << "x_O counts from mouse Y in metres";
  EXPECT_EQ(rows[2].tb_counts_z, 25) << "z_O counts from mouse X in metres";
  EXPECT_DOUBLE_EQ(rows[1].joint_theta_rad, -0.05) << "theta_paper = -theta_code";
  EXPECT_DOUBLE_EQ(rows[2].joint_theta_rad, 0.02) << "theta_paper = -theta_code";
  EXPECT_DOUBLE_EQ(rows[1].joint_d_m, -0.003) << "d as published";
  EXPECT_NEAR(rows[1].phi_imu_rad, 0.1, 1e-12) << "phi from the EE-IMU quaternion";
  EXPECT_FALSE(rows[0].in_contact);
  EXPECT_TRUE(rows[1].in_contact);
  EXPECT_NEAR(rows[1].mocap_p_W_wall.y(), 2.0, 1e-15);

  FlightCsvOptions swapped;
  swapped.axis_map = ParseTrackballAxisMap("x=-X,z=+Y");
  const std::vector<LogRow> other = ReadFlightCsv(path, swapped);
  EXPECT_EQ(other[2].tb_counts_x, -25) << "x_O = -X";
  EXPECT_EQ(other[2].tb_counts_z, -7) << "z_O = +Y";
}

// the optional X13 columns: counts or metres of its own ball (pi D13 / N13), the X19's axis map
TEST(FlightCsvTest, TheOptionalX13ColumnsGiveTheSecondBall) {
  std::string header = kHeader;
  header = header.substr(0, header.size() - 1) + ",tb2_mouse_x_counts,tb2_mouse_y_counts\n";
  std::string row = Row(0.05, 10 * kK0, -3 * kK0, 0.05, 0.1, 1);
  row = row.substr(0, row.size() - 1) + ",4,-9\n";
  std::vector<LogRow> rows =
      ReadFlightCsv(WriteTemp("tacsim_flight_x13.csv", header + row), FlightCsvOptions{});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].tb2_counts_x, -9) << "x_O from mouse Y";
  EXPECT_EQ(rows[0].tb2_counts_z, 4) << "z_O from mouse X";
  const FlightCsvOptions options;
  header = header.substr(0, header.find(",tb2_")) + ",tb2_mouse_x_m,tb2_mouse_y_m\n";
  row = row.substr(0, row.rfind(",4,-9")) + "," +
        std::to_string(6 * options.trackball_x13_m_per_count) + ",0\n";
  rows = ReadFlightCsv(WriteTemp("tacsim_flight_x13m.csv", header + row), options);
  EXPECT_EQ(rows[0].tb2_counts_z, 6) << "metres of the X13 ball";
  const std::string plain = std::string(kHeader) + Row(0.05, 10 * kK0, -3 * kK0, 0.05, 0.1, 1);
  EXPECT_EQ(ReadFlightCsv(WriteTemp("tacsim_flight_no_x13.csv", plain), options)[0].tb2_counts_z, 0)
      << "without the columns: 0";
}

TEST(FlightCsvTest, ContactWindowFromOptionsWhenThereIsNoColumn) {
  std::string header = kHeader;
  header = header.substr(0, header.rfind(",in_contact")) + "\n";
  std::string text = header;
  for (int i = 0; i < 5; ++i) {
    std::string row = Row(0.05 * i, 0, 0, 0, 0, 0);
    text += row.substr(0, row.rfind(',')) + "\n";
  }
  const std::string path = WriteTemp("tacsim_flight_window.csv", text);
  EXPECT_THROW(ReadFlightCsv(path, FlightCsvOptions{}), std::runtime_error)
      << "no in_contact and no t_contact";
  FlightCsvOptions options;
  options.t_contact_s = 0.05;
  options.t_end_s = 0.15;
  const std::vector<LogRow> rows = ReadFlightCsv(path, options);
  EXPECT_FALSE(rows[0].in_contact);
  EXPECT_TRUE(rows[1].in_contact);
  EXPECT_TRUE(rows[2].in_contact);
  EXPECT_FALSE(rows[3].in_contact);
}

TEST(FlightCsvTest, ErrorsNameFileLineAndColumn) {
  const std::string missing =
      WriteTemp("tacsim_flight_missing.csv", "t_s,joint_theta_code_rad\n1,2\n");
  try {
    ReadFlightCsv(missing, FlightCsvOptions{});
    FAIL() << "missing columns accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing + ":1: missing column 'joint_d_m'"),
              std::string::npos)
        << e.what();
  }
  std::string bad_row = Row(0.05, 0, 0, 0, 0, 1);
  bad_row.replace(bad_row.find("-0.003"), 6, "abc");
  const std::string bad =
      WriteTemp("tacsim_flight_bad.csv", std::string(kHeader) + Row(0.0, 0, 0, 0, 0, 0) + bad_row);
  try {
    ReadFlightCsv(bad, FlightCsvOptions{});
    FAIL() << "bad number accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":3: column joint_d_m"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ParseTrackballAxisMap("x=Y"), std::invalid_argument);
  EXPECT_THROW(ParseTrackballAxisMap("x=Y,z=Y"), std::invalid_argument);
  EXPECT_THROW(ParseTrackballAxisMap("x=+Q,z=X"), std::invalid_argument);
}

TEST(FlightCsvTest, FlightLayoutOfASyntheticLogReplaysToTheSameEstimate) {
  // write a synthetic log in the flight layout (mouse X = z_O, Y = x_O, theta_code = -theta) and
  // check that the replay of both gives the same estimate within rounding
  const std::vector<Eigen::Vector2d> path = test::Line(0.6, 0.1, 15.0);
  test::SyntheticOptions o;
  o.theta_rad = 2.0 * kDeg;
  o.phi_imu_rad = 3.0 * kDeg;
  std::vector<LogRow> rows = test::MakeLog(path, path, o);
  test::WriteCounts(path, kK0, o.phi_imu_rad, o.pre_contact_rows, &rows);
  std::string text = kHeader;
  for (const LogRow& r : rows) {
    const Eigen::Quaterniond q(Rx(0.0) * Ry(r.phi_imu_rad));
    char line[1024];
    std::snprintf(line, sizeof(line),
                  "%.6f,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                  "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n",
                  1e-6 * r.t_us, r.tb_counts_z * kK0, r.tb_counts_x * kK0, r.joint_d_m,
                  -r.joint_theta_rad, q.w(), q.x(), q.y(), q.z(), r.mocap_p_WB.x(),
                  r.mocap_p_WB.y(), r.mocap_p_WB.z(), r.mocap_q_WB.w(), r.mocap_q_WB.x(),
                  r.mocap_q_WB.y(), r.mocap_q_WB.z(), r.mocap_p_W_wall.x(), r.mocap_p_W_wall.y(),
                  r.mocap_p_W_wall.z(), r.mocap_q_W_wall.w(), r.mocap_q_W_wall.x(),
                  r.mocap_q_W_wall.y(), r.mocap_q_W_wall.z(), r.in_contact ? 1 : 0);
    text += line;
  }
  const std::vector<LogRow> flight =
      ReadFlightCsv(WriteTemp("tacsim_flight_synthetic.csv", text), FlightCsvOptions{});
  ASSERT_EQ(flight.size(), rows.size());
  const estimator::EstimatorParams params;
  const std::vector<LogRow> a = ReplayEstimator(rows, params, TransitionsFromLog(rows));
  const std::vector<LogRow> b = ReplayEstimator(flight, params, TransitionsFromLog(flight));
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(flight[i].tb_counts_x, rows[i].tb_counts_x) << "counts_x row " << i;
    EXPECT_EQ(flight[i].tb_counts_z, rows[i].tb_counts_z) << "counts_z row " << i;
    ASSERT_LT((a[i].p_SO_est - b[i].p_SO_est).norm(), 1e-9) << "p_SO_est row " << i;
    ASSERT_NEAR(a[i].gamma_SB_est_rad, b[i].gamma_SB_est_rad, 1e-12) << "gamma_SB_est row " << i;
  }
}

}  // namespace
}  // namespace tacsim::metrics
