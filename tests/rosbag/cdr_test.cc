// CDR decoding: round trips of the flight message types through an independent encoder in both
// byte orders, alignment relative to the payload start, and every cut-off payload refused.
#include "rosbag/cdr.h"

#include <gtest/gtest.h>

#include <functional>

#include "rosbag/cdr_writer.h"
#include "rosbag/messages.h"

namespace tacsim::rosbag {
namespace {

using test::CdrWriter;
namespace msg = rosbag::msg;

class CdrRoundTrip : public ::testing::TestWithParam<bool> {};  // little-endian?

TEST_P(CdrRoundTrip, PrimitivesAlignRelativeToThePayloadStart) {
  CdrWriter w(GetParam());
  w.Put<std::uint8_t>(1).Put<double>(2.5).Put<std::uint8_t>(7).Put<std::uint16_t>(0xBEEF);
  w.Put<std::int32_t>(-5).Put<std::uint8_t>(0).Put<std::int64_t>(-1234567890123LL);
  w.Put<float>(1.125f).Str("ab").Put<std::uint64_t>(~0ULL);
  // 1 + 7 pad + 8 + 1 + 1 pad + 2 + 4 + 1 + 7 pad + 8 + 4 + 4 + 3 + 5 pad + 8 = 64
  ASSERT_EQ(w.Bytes().size(), 4u + 64u);
  CdrReader r(w.Bytes().data(), w.Bytes().size());
  EXPECT_EQ(r.LittleEndian(), GetParam());
  EXPECT_TRUE(r.Bool());
  EXPECT_EQ(r.F64(), 2.5);
  EXPECT_EQ(r.U8(), 7);
  EXPECT_EQ(r.U16(), 0xBEEF);
  EXPECT_EQ(r.I32(), -5);
  EXPECT_FALSE(r.Bool());
  EXPECT_EQ(r.I64(), -1234567890123LL);
  EXPECT_EQ(r.F32(), 1.125f);
  EXPECT_EQ(r.String(), "ab");
  EXPECT_EQ(r.U64(), ~0ULL);
  EXPECT_EQ(r.Remaining(), 0u);
}

TEST_P(CdrRoundTrip, PointPoseVector3Stamped) {
  CdrWriter p(GetParam());
  p.Header(12, 345, "world").Put(1.0).Put(-2.0).Put(3.5);
  const auto point = msg::Decode<msg::PointStamped>(p.Bytes().data(), p.Bytes().size());
  EXPECT_EQ(point.header.stamp.sec, 12);
  EXPECT_EQ(point.header.stamp.nanosec, 345u);
  EXPECT_EQ(point.header.stamp.Nanoseconds(), 12000000345LL);
  EXPECT_EQ(point.header.frame_id, "world");
  EXPECT_EQ(point.point.x, 1.0);
  EXPECT_EQ(point.point.y, -2.0);
  EXPECT_EQ(point.point.z, 3.5);

  CdrWriter v(GetParam());
  v.Header(-1, 999999999, "").Put(0.25).Put(0.5).Put(-0.75);
  const auto vec = msg::Decode<msg::Vector3Stamped>(v.Bytes().data(), v.Bytes().size());
  EXPECT_EQ(vec.header.stamp.sec, -1);
  EXPECT_EQ(vec.header.frame_id, "");
  EXPECT_EQ(vec.vector.z, -0.75);

  CdrWriter s(GetParam());
  s.Header(7, 8, "base_link").Put(1.0).Put(2.0).Put(3.0).Put(0.1).Put(0.2).Put(0.3).Put(0.9);
  const auto pose = msg::Decode<msg::PoseStamped>(s.Bytes().data(), s.Bytes().size());
  EXPECT_EQ(pose.header.frame_id, "base_link");
  EXPECT_EQ(pose.pose.position.y, 2.0);
  EXPECT_EQ(pose.pose.orientation.x, 0.1);
  EXPECT_EQ(pose.pose.orientation.w, 0.9);
}

TEST_P(CdrRoundTrip, ImuJointStateBoolString) {
  CdrWriter i(GetParam());
  i.Header(100, 5, "imu");
  for (double d : {0.0, 0.0, 0.0, 1.0}) i.Put(d);
  for (int k = 0; k < 9; ++k) i.Put(0.01 * k);
  for (double d : {0.1, -0.2, 0.3}) i.Put(d);
  for (int k = 0; k < 9; ++k) i.Put(-1.0 * k);
  for (double d : {0.0, 0.0, 9.81}) i.Put(d);
  for (int k = 0; k < 9; ++k) i.Put(100.0 + k);
  ASSERT_EQ(i.Bytes().size(), 4u + 16u /* stamp, "imu" */ + 37u * 8u);
  const auto imu = msg::Decode<msg::Imu>(i.Bytes().data(), i.Bytes().size());
  EXPECT_EQ(imu.header.stamp.sec, 100);
  EXPECT_EQ(imu.orientation.w, 1.0);
  EXPECT_EQ(imu.orientation_covariance[8], 0.08);
  EXPECT_EQ(imu.angular_velocity.y, -0.2);
  EXPECT_EQ(imu.angular_velocity_covariance[3], -3.0);
  EXPECT_EQ(imu.linear_acceleration.z, 9.81);
  EXPECT_EQ(imu.linear_acceleration_covariance[0], 100.0);

  CdrWriter j(GetParam());
  j.Header(1, 2, "arm").Put<std::uint32_t>(2).Str("joint_a").Str("j2");
  j.F64s({0.5, -0.5}).F64s({}).F64s({1.0, 2.0});
  const auto js = msg::Decode<msg::JointState>(j.Bytes().data(), j.Bytes().size());
  ASSERT_EQ(js.name.size(), 2u);
  EXPECT_EQ(js.name[0], "joint_a");
  EXPECT_EQ(js.name[1], "j2");
  EXPECT_EQ(js.position, (std::vector<double>{0.5, -0.5}));
  EXPECT_TRUE(js.velocity.empty());
  EXPECT_EQ(js.effort, (std::vector<double>{1.0, 2.0}));

  CdrWriter b(GetParam());
  b.Put<std::uint8_t>(1);
  EXPECT_TRUE(msg::Decode<msg::Bool>(b.Bytes().data(), b.Bytes().size()).data);
  CdrWriter t(GetParam());
  t.Str("Hello World: 1");
  EXPECT_EQ(msg::Decode<msg::String>(t.Bytes().data(), t.Bytes().size()).data, "Hello World: 1");
}

// every proper prefix of a message is refused with a CdrError, none read past the buffer
TEST_P(CdrRoundTrip, EveryCutOffPayloadIsRefused) {
  CdrWriter j(GetParam());
  j.Header(1, 2, "arm").Put<std::uint32_t>(1).Str("j").F64s({0.5}).F64s({0.25}).F64s({1.0});
  CdrWriter i(GetParam());
  i.Header(100, 5, "imu");
  for (int k = 0; k < 37; ++k) i.Put(1.0 * k);
  CdrWriter p(GetParam());
  p.Header(1, 2, "map").Put(1.0).Put(2.0).Put(3.0).Put(0.0).Put(0.0).Put(0.0).Put(1.0);
  using Decode = std::function<void(const std::uint8_t*, std::size_t)>;
  const std::vector<std::pair<std::vector<std::uint8_t>, Decode>> cases = {
      {j.Bytes(), [](const std::uint8_t* d, std::size_t n) { msg::Decode<msg::JointState>(d, n); }},
      {i.Bytes(), [](const std::uint8_t* d, std::size_t n) { msg::Decode<msg::Imu>(d, n); }},
      {p.Bytes(),
       [](const std::uint8_t* d, std::size_t n) { msg::Decode<msg::PoseStamped>(d, n); }},
  };
  for (const auto& [bytes, decode] : cases) {
    EXPECT_NO_THROW(decode(bytes.data(), bytes.size()));
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      // a copy of exactly n bytes, so a read past it is a heap overflow the sanitizers see
      std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(n));
      EXPECT_THROW(decode(cut.data(), cut.size()), CdrError) << "cut at " << n;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothByteOrders, CdrRoundTrip, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "little" : "big"; });

TEST(Cdr, RefusesOtherEncapsulationsAndBadValues) {
  const std::vector<std::uint8_t> pl_cdr = {0x00, 0x03, 0x00, 0x00, 1, 0, 0, 0};
  EXPECT_THROW(CdrReader(pl_cdr.data(), pl_cdr.size()), CdrError);
  const std::vector<std::uint8_t> xcdr2 = {0x00, 0x07, 0x00, 0x00, 1, 0, 0, 0};
  EXPECT_THROW(CdrReader(xcdr2.data(), xcdr2.size()), CdrError);
  const std::vector<std::uint8_t> bad_bool = {0x00, 0x01, 0x00, 0x00, 2};
  EXPECT_THROW(msg::Decode<msg::Bool>(bad_bool.data(), bad_bool.size()), CdrError);
  // a string without its NUL, and a sequence claiming more elements than bytes remain
  const std::vector<std::uint8_t> no_nul = {0x00, 0x01, 0x00, 0x00, 2, 0, 0, 0, 'a', 'b'};
  EXPECT_THROW(msg::Decode<msg::String>(no_nul.data(), no_nul.size()), CdrError);
  CdrWriter j(true);
  j.Header(0, 0, "").Put<std::uint32_t>(0xFFFFFFFFu);
  EXPECT_THROW(msg::Decode<msg::JointState>(j.Bytes().data(), j.Bytes().size()), CdrError);
  // an empty string written with length 0 (no NUL) is accepted
  const std::vector<std::uint8_t> empty = {0x00, 0x01, 0x00, 0x00, 0, 0, 0, 0};
  EXPECT_EQ(msg::Decode<msg::String>(empty.data(), empty.size()).data, "");
}

}  // namespace
}  // namespace tacsim::rosbag
