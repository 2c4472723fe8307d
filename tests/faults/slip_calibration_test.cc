// Unit: the slip calibration table is well formed and interpolated as documented.
#include "faults/slip_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tacsim::faults {
namespace {

TEST(SlipCalibration, TableCoversZeroToOneMonotonically) {
  int rows = 0;
  const SlipSetting* table = SlipCalibrationTable(&rows);
  ASSERT_GE(rows, 2);
  EXPECT_EQ(table[0].severity, 0.0);
  EXPECT_EQ(table[rows - 1].severity, 1.0);
  for (int i = 1; i < rows; ++i) {
    EXPECT_GT(table[i].severity, table[i - 1].severity);
    // more slip = less grip or more bearing drag
    EXPECT_LE(table[i].friction, table[i - 1].friction);
    EXPECT_GT(table[i].damping_nmspr, 0.0);
  }
}

TEST(SlipCalibration, InterpolatesBetweenRowsAndHitsRowsExactly) {
  int rows = 0;
  const SlipSetting* table = SlipCalibrationTable(&rows);
  for (int i = 0; i < rows; ++i) {
    const SlipSetting s = SlipSettingForSeverity(table[i].severity);
    EXPECT_NEAR(s.friction, table[i].friction, 1e-12);
    EXPECT_NEAR(s.damping_nmspr, table[i].damping_nmspr, 1e-12 * table[i].damping_nmspr);
  }
  for (int i = 1; i < rows; ++i) {
    const double mid = 0.5 * (table[i - 1].severity + table[i].severity);
    const SlipSetting s = SlipSettingForSeverity(mid);
    EXPECT_NEAR(s.friction, 0.5 * (table[i - 1].friction + table[i].friction), 1e-12);
    // geometric mean: linear in log(damping)
    EXPECT_NEAR(s.damping_nmspr, std::sqrt(table[i - 1].damping_nmspr * table[i].damping_nmspr),
                1e-9 * table[i].damping_nmspr);
  }
}

TEST(SlipCalibration, ClampsOutOfRangeSeverity) {
  int rows = 0;
  const SlipSetting* table = SlipCalibrationTable(&rows);
  EXPECT_EQ(SlipSettingForSeverity(-1.0).friction, table[0].friction);
  EXPECT_EQ(SlipSettingForSeverity(2.0).friction, table[rows - 1].friction);
}

}  // namespace
}  // namespace tacsim::faults
