// Integer tick clock, periodic rates, PeriodTicks and the asynchronous (mocap) stamps.

#include "core/time.h"

#include <gtest/gtest.h>

namespace tacsim {
namespace {

TEST(TickClockTest, ConvertsTicksAtOneKilohertz) {
  const TickClock clock{1000};
  EXPECT_EQ(clock.ToMicros(0), 0) << "t_us of tick 0";
  EXPECT_EQ(clock.ToMicros(1234), 1234000) << "t_us of tick 1234";
  EXPECT_DOUBLE_EQ(clock.ToSeconds(2500), 2.5) << "t_s of tick 2500";
  EXPECT_DOUBLE_EQ(clock.dt_s(), 0.001) << "dt_s";
  EXPECT_EQ(clock.rate_hz(), 1000) << "physics rate";
  EXPECT_EQ(clock.TickAtOrAfter(0), 0) << "tick at or after 0 us";
  EXPECT_EQ(clock.TickAtOrAfter(8000), 8) << "tick at or after 8000 us";
  EXPECT_EQ(clock.TickAtOrAfter(8333), 9) << "tick at or after 8333 us";
  EXPECT_EQ(clock.TickAtOrAfter(8001), 9) << "tick at or after 8001 us";
}

TEST(TickClockTest, LongRunsDoNotDrift) {
  const TickClock clock{500};  // 2 kHz
  EXPECT_EQ(clock.ToMicros(7200000), 3600000000LL) << "t_us after one hour at 2 kHz";
  EXPECT_EQ(clock.rate_hz(), 2000) << "physics rate at dt = 500 us";
}

TEST(RateTest, DueEveryPeriodFromTheOffset) {
  const Rate rate{50, 10};  // 20 Hz at 1 kHz, first sample at tick 10
  EXPECT_FALSE(rate.Due(0)) << "due before the offset";
  EXPECT_FALSE(rate.Due(9)) << "due at tick 9";
  EXPECT_TRUE(rate.Due(10)) << "due at the offset";
  EXPECT_FALSE(rate.Due(11)) << "due at tick 11";
  EXPECT_TRUE(rate.Due(60)) << "due one period after the offset";
  EXPECT_TRUE(rate.Due(1010)) << "due at tick 1010";
  EXPECT_EQ(rate.SampleIndex(10), 0) << "sample index at the offset";
  EXPECT_EQ(rate.SampleIndex(1010), 20) << "sample index at tick 1010";
  int due = 0;
  for (Tick t = 0; t < 1000; ++t) due += rate.Due(t) ? 1 : 0;
  EXPECT_EQ(due, 20) << "samples of a 20 Hz rate in one second (ticks 10..960)";
}

TEST(RateTest, DefaultRateIsDueEveryTick) {
  const Rate rate;
  for (Tick t = 0; t < 5; ++t) EXPECT_TRUE(rate.Due(t)) << "default rate due at tick " << t;
}

TEST(PeriodTicksTest, DividingRates) {
  EXPECT_EQ(PeriodTicks(20.0, 1000), 50) << "trackball 20 Hz";
  EXPECT_EQ(PeriodTicks(25.0, 1000), 40) << "joints 25 Hz";
  EXPECT_EQ(PeriodTicks(250.0, 1000), 4) << "IMU 250 Hz";
  EXPECT_EQ(PeriodTicks(1000.0, 1000), 1) << "physics rate itself";
  EXPECT_EQ(PeriodTicks(0.5, 1000), 2000) << "0.5 Hz";
}

TEST(PeriodTicksTest, NonDividingAndInvalidRatesAreZero) {
  EXPECT_EQ(PeriodTicks(120.0, 1000), 0) << "120 Hz does not divide 1 kHz";
  EXPECT_EQ(PeriodTicks(3.0, 1000), 0) << "3 Hz does not divide 1 kHz";
  EXPECT_EQ(PeriodTicks(2000.0, 1000), 0) << "faster than physics";
  EXPECT_EQ(PeriodTicks(0.0, 1000), 0) << "zero rate";
  EXPECT_EQ(PeriodTicks(-20.0, 1000), 0) << "negative rate";
  EXPECT_EQ(PeriodTicks(19.9, 1000), 0) << "19.9 Hz";
}

TEST(AsyncRateTest, StampsAreExactRoundedMicroseconds) {
  const AsyncRate mocap{120.0};
  EXPECT_EQ(mocap.StampMicros(0), 0) << "stamp of sample 0";
  EXPECT_EQ(mocap.StampMicros(1), 8333) << "stamp of sample 1 (8333.33 us)";
  EXPECT_EQ(mocap.StampMicros(2), 16667) << "stamp of sample 2 (16666.67 us)";
  EXPECT_EQ(mocap.StampMicros(3), 25000) << "stamp of sample 3";
  EXPECT_EQ(mocap.StampMicros(120), 1000000) << "stamp of sample 120";
  EXPECT_EQ(mocap.StampMicros(432000), 3600000000LL) << "stamp after one hour (no drift)";
  // visible at the first physics tick at or after the stamp
  const TickClock clock{1000};
  EXPECT_EQ(clock.TickAtOrAfter(mocap.StampMicros(1)), 9) << "tick of mocap sample 1";
  EXPECT_EQ(clock.TickAtOrAfter(mocap.StampMicros(3)), 25) << "tick of mocap sample 3";
}

}  // namespace
}  // namespace tacsim
