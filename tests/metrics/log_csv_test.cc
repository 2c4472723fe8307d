// log.csv reader and writer on hostile input (regressions of fuzz/fuzz_log_csv.cc findings) and on
// a full disk: integer columns out of their type's range (undefined behaviour in the cast), times
// so large that the estimator's time differences overflow, negative times written in a form that
// does not read back, and a write that fails with ENOSPC.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "metrics/flight_csv.h"
#include "metrics/run_log.h"

namespace tacsim::metrics {
namespace {

using ::testing::HasSubstr;

std::string Header() {
  std::string text;
  for (const std::string& name : LogColumns()) text += (text.empty() ? "" : ",") + name;
  return text + "\n";
}

// a row of zeros with `column` set to `value`
std::string RowWith(const std::string& column, const std::string& value) {
  std::string text;
  for (const std::string& name : LogColumns()) {
    text += (text.empty() ? "" : ",") + (name == column ? value : std::string("0"));
  }
  return text + "\n";
}

// the message ParseLogCsv throws for `text`, "" when it parses
std::string ParseError(const std::string& text) {
  std::istringstream in(text);
  try {
    ParseLogCsv(in, "fuzz.csv");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(LogCsvTest, IntegerColumnsOutsideTheirTypeAreErrorsNotUndefinedCasts) {
  // fuzz finding: fault_flags = -2 was cast to uint32_t
  EXPECT_THAT(ParseError(Header() + RowWith("fault_flags", "-2")),
              HasSubstr("fuzz.csv:2: column fault_flags: integer out of range '-2'"));
  EXPECT_THAT(ParseError(Header() + RowWith("mission_state", "1e10")),
              HasSubstr("fuzz.csv:2: column mission_state: integer out of range"));
  EXPECT_THAT(ParseError(Header() + RowWith("tb_counts_x", "nan")),
              HasSubstr("fuzz.csv:2: column tb_counts_x: integer out of range 'nan'"));
  EXPECT_EQ(ParseError(Header() + RowWith("fault_flags", "4294967295")), "")
      << "the largest uint32 is a valid fault_flags";
}

TEST(LogCsvTest, TimesAndCountsBeyond2To53AreRejected) {
  // fuzz finding: t_s = -9.3e12 s gave INT64_MIN microseconds, and the estimator's joint age
  // (t - INT64_MIN) overflowed
  EXPECT_THAT(ParseError(Header() + RowWith("joint_t_s", "-9300000000000")),
              HasSubstr("fuzz.csv:2: column joint_t_s: integer out of range"));
  EXPECT_THAT(ParseError(Header() + RowWith("tb_counts_z", "9007199254740994")),
              HasSubstr("column tb_counts_z: integer out of range"));
  EXPECT_EQ(ParseError(Header() + RowWith("tb_counts_z", "9007199254740992")), "");
  // an epoch time stamp (seconds since 1970) is fine
  EXPECT_EQ(ParseError(Header() + RowWith("t_s", "1765612800.123456")), "");
}

// rows written to a scratch file and read back
std::vector<LogRow> WrittenAndReadBack(const std::vector<LogRow>& rows, const std::string& name) {
  const std::string path = ::testing::TempDir() + name;
  WriteLogCsv(rows, path);
  return ReadLogCsv(path);
}

TEST(LogCsvTest, NegativeTimesSurviveAWriteAndRead) {
  // fuzz finding: -291231 us was written as "0.-291231" (a replayed flight can start before 0)
  std::vector<LogRow> rows(1);
  rows[0].t_us = -1291231;
  rows[0].imu_t_us = -291231;
  rows[0].joint_t_us = -5;
  const std::vector<LogRow> back = WrittenAndReadBack(rows, "tacsim_negative_times.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].t_us, -1291231);
  EXPECT_EQ(back[0].imu_t_us, -291231);
  EXPECT_EQ(back[0].joint_t_us, -5);
}

TEST(LogCsvTest, TimesUpTo2To53MicrosecondsSurviveAWriteAndRead) {
  // fuzz finding: 4503599627.370497 s is not a double, so a time read back through strtod came
  // back one microsecond off and a second write differed from the first
  std::vector<LogRow> rows(1);
  rows[0].t_us = 9007199254740991;  // 2^53 - 1, the largest accepted
  rows[0].tb_t_us = 4503599627370497;
  rows[0].joint_t_us = -9007199254740991;
  rows[0].imu_t_us = 1765612800123457;
  const std::vector<LogRow> back = WrittenAndReadBack(rows, "tacsim_large_times.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].t_us, rows[0].t_us) << "t_s";
  EXPECT_EQ(back[0].tb_t_us, rows[0].tb_t_us) << "tb_t_s";
  EXPECT_EQ(back[0].joint_t_us, rows[0].joint_t_us) << "joint_t_s";
  EXPECT_EQ(back[0].imu_t_us, rows[0].imu_t_us) << "imu_t_s";
  EXPECT_THAT(ParseError(Header() + RowWith("t_s", "9007199254.740993")),
              HasSubstr("column t_s: integer out of range '9007199254.740993'"));
  EXPECT_EQ(ParseError(Header() + RowWith("t_s", "1.5e3")), "") << "other number forms still read";
}

TEST(LogCsvTest, CountsAbove2To52SurviveAWriteAndRead) {
  // fuzz finding (CI): a count was rounded as value + 0.5, which above 2^52 is itself rounded
  // to an even double, so 4503599627370497 read back as ...498 and a second write differed
  std::vector<LogRow> rows(1);
  rows[0].tb_counts_x = 4503599627370497;  // 2^52 + 1
  rows[0].tb_counts_z = -4503599627370497;
  rows[0].tb2_counts_x = 9007199254740991;  // 2^53 - 1
  rows[0].tb2_counts_z = 7;
  const std::vector<LogRow> back = WrittenAndReadBack(rows, "tacsim_large_counts.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].tb_counts_x, rows[0].tb_counts_x) << "tb_counts_x";
  EXPECT_EQ(back[0].tb_counts_z, rows[0].tb_counts_z) << "tb_counts_z";
  EXPECT_EQ(back[0].tb2_counts_x, rows[0].tb2_counts_x) << "tb2_counts_x";
  EXPECT_EQ(back[0].tb2_counts_z, rows[0].tb2_counts_z) << "tb2_counts_z";
}

TEST(LogCsvTest, FlightCsvTimesOutOfRangeNameLineAndColumn) {
  std::istringstream in(
      "t_s,tb_mouse_x_counts,tb_mouse_y_counts,joint_d_m,joint_theta_code_rad,imu_qw,imu_qx,"
      "imu_qy,imu_qz,body_x_m,body_y_m,body_z_m,body_qw,body_qx,body_qy,body_qz,wall_x_m,"
      "wall_y_m,wall_z_m,wall_qw,wall_qx,wall_qy,wall_qz,in_contact\n"
      "1e300,0,0,0,0,1,0,0,0,0,0,0,1,0,0,0,0,0,0,1,0,0,0,1\n");
  try {
    ParseFlightCsv(in, "flight.csv", FlightCsvOptions{});
    ADD_FAILURE() << "t_s = 1e300 was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("flight.csv:2: column t_s: out of range"));
  }
}

TEST(LogCsvTest, FullDiskIsAnErrorNamingThePathAndTheReason) {
  // every write to /dev/full fails with ENOSPC, as on a full disk
  const std::vector<LogRow> rows(2000);
  try {
    WriteLogCsv(rows, "/dev/full");
    ADD_FAILURE() << "writing to /dev/full succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/full: cannot write log: No space left on device"));
  }
}

}  // namespace
}  // namespace tacsim::metrics
