#include "control/contact_detector.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tacsim::control {
namespace {

constexpr int64_t kTickUs = 50000;                          // 20 Hz planner
const double kK0 = 3.14159265358979323846 * 0.019 / 425.0;  // 1.4045e-4 m/count

ContactDetectorParams Params() {
  ContactDetectorParams p;  // paper values: 1 mm, 3 cm, 3 s; ours: 0.5 s lost, 0.25 s regain
  p.k_m_per_count = kK0;
  return p;
}

JointSample Joint(int64_t t_us, double d_m) {
  JointSample j;
  j.t_us = t_us;
  j.d_m = d_m;
  return j;
}

TrackballSample Ball(int64_t t_us, int64_t x, int64_t z) {
  TrackballSample b;
  b.t_us = t_us;
  b.counts_x = x;
  b.counts_z = z;
  return b;
}

// Feeds a constant d from t0 for n ticks; returns the tick index of the first event of `type`,
// or -1.
int TicksUntil(ContactDetector* detector, int64_t t0_us, int n, double d_m, ContactEvent type,
               int64_t counts_x = 0, int64_t counts_z = 0) {
  for (int i = 0; i < n; ++i) {
    const int64_t t = t0_us + i * kTickUs;
    if (detector->Update(t, Joint(t, d_m), Ball(t, counts_x, counts_z)) == type) return i;
  }
  return -1;
}

TEST(ContactDetectorTest, CompressionHeldForMoreThanThreeSecondsIsStableContact) {
  ContactDetector detector(Params());
  detector.Reset(Ball(0, 0, 0));
  const int64_t t0 = 10'000'000;
  // d = -2 mm from t0 on: no contact at +2.9 s nor at exactly +3.0 s (must be MORE than 3 s)
  for (int i = 0; i <= 60; ++i) {
    const int64_t t = t0 + i * kTickUs;
    EXPECT_EQ(detector.Update(t, Joint(t, -0.002), Ball(t, 0, 0)), ContactEvent::kNone)
        << "stable contact already after " << 0.05 * i << " s of compression";
  }
  EXPECT_TRUE(detector.condition()) << "contact condition with |d| = 2 mm";
  EXPECT_FALSE(detector.in_contact()) << "in contact after 3.0 s";
  // first tick past 3 s: +3.05 s (< 3.1 s)
  const int64_t t = t0 + 61 * kTickUs;
  EXPECT_EQ(detector.Update(t, Joint(t, -0.002), Ball(t, 0, 0)), ContactEvent::kStableContact)
      << "no stable contact 3.05 s after the compression started";
  EXPECT_TRUE(detector.in_contact());
}

TEST(ContactDetectorTest, AGapReArmsTheTimer) {
  ContactDetector detector(Params());
  detector.Reset(Ball(0, 0, 0));
  // pressed 0 .. 2.5 s (51 ticks), released at 2.55 s, pressed again from 2.6 s
  EXPECT_EQ(TicksUntil(&detector, 0, 51, -0.002, ContactEvent::kStableContact), -1);
  EXPECT_EQ(detector.Update(51 * kTickUs, Joint(51 * kTickUs, 0.0), Ball(51 * kTickUs, 0, 0)),
            ContactEvent::kNone);
  const int64_t t_restart = 52 * kTickUs;
  const int tick = TicksUntil(&detector, t_restart, 200, -0.002, ContactEvent::kStableContact);
  // the hold counts from the restart: 3.05 s = 61 ticks later, at 2.6 + 3.05 = 5.65 s
  EXPECT_EQ(tick, 61) << "stable contact tick after the gap (61 = 3.05 s after the restart)";
}

TEST(ContactDetectorTest, CompressionThresholdIsOneMillimetreEitherSign) {
  {
    ContactDetector detector(Params());
    detector.Reset(Ball(0, 0, 0));
    EXPECT_EQ(TicksUntil(&detector, 0, 200, -0.0009, ContactEvent::kStableContact), -1)
        << "|d| = 0.9 mm must not count as contact";
  }
  {
    ContactDetector detector(Params());
    detector.Reset(Ball(0, 0, 0));
    EXPECT_EQ(TicksUntil(&detector, 0, 200, -0.0011, ContactEvent::kStableContact), 61)
        << "|d| = 1.1 mm must count";
  }
  {
    ContactDetector detector(Params());
    detector.Reset(Ball(0, 0, 0));
    EXPECT_EQ(TicksUntil(&detector, 0, 200, +0.0011, ContactEvent::kStableContact), 61)
        << "the condition is on |d|";
  }
}

TEST(ContactDetectorTest, TrackballDisplacementAloneGivesContact) {
  // 3 cm / k0 = 213.6 counts; the origin is the Reset sample (the driver's setZero)
  {
    ContactDetector detector(Params());
    detector.Reset(Ball(0, 1000, -500));
    EXPECT_EQ(TicksUntil(&detector, 0, 200, 0.0, ContactEvent::kStableContact, 1000 + 213, -500),
              -1)
        << "213 counts = 2.99 cm must not count";
    EXPECT_NEAR(detector.trackball_displacement_m(), 213 * kK0, 1e-12);
  }
  {
    ContactDetector detector(Params());
    detector.Reset(Ball(0, 1000, -500));
    EXPECT_EQ(TicksUntil(&detector, 0, 200, 0.0, ContactEvent::kStableContact, 1000 + 214, -500),
              61)
        << "214 counts = 3.006 cm held 3.05 s";
  }
  {
    // displacement is the norm over both axes: hypot(130, 170) = 214.0 counts
    ContactDetector detector(Params());
    detector.Reset(Ball(0, 0, 0));
    EXPECT_EQ(TicksUntil(&detector, 0, 200, 0.0, ContactEvent::kStableContact, 130, 170), 61)
        << "x-z displacement norm";
  }
  {
    // the scale comes from the parameter: with k = 2 k0, 107 counts are 3.006 cm
    ContactDetectorParams p = Params();
    p.k_m_per_count = 2.0 * kK0;
    ContactDetector detector(p);
    detector.Reset(Ball(0, 0, 0));
    EXPECT_EQ(TicksUntil(&detector, 0, 200, 0.0, ContactEvent::kStableContact, 107, 0), 61)
        << "trackball scale parameter";
  }
}

TEST(ContactDetectorTest, LossNeedsSmallCompressionAndNoRollingAndRegainNeedsCompression) {
  ContactDetector detector(Params());
  detector.Reset(Ball(0, 0, 0));
  ASSERT_EQ(TicksUntil(&detector, 0, 100, -0.003, ContactEvent::kStableContact), 61);
  int64_t t = 61 * kTickUs;
  // d = 0 but the ball keeps rolling (sliding along the wall): still in contact
  int64_t counts = 0;
  for (int i = 1; i <= 100; ++i) {
    t += kTickUs;
    counts += 30;
    EXPECT_EQ(detector.Update(t, Joint(t, 0.0), Ball(t, counts, 0)), ContactEvent::kNone)
        << "contact lost while the trackball rolls";
  }
  // now the ball stops too: lost on the first tick more than 0.5 s after the last evidence
  const int64_t t_last_evidence = t;
  int lost_tick = -1;
  for (int i = 1; i <= 40 && lost_tick < 0; ++i) {
    t += kTickUs;
    if (detector.Update(t, Joint(t, -0.0005), Ball(t, counts, 0)) == ContactEvent::kContactLost) {
      lost_tick = i;
    }
  }
  EXPECT_EQ(lost_tick, 11) << "loss 0.55 s after the last evidence (ticks)";
  EXPECT_EQ(detector.phase(), ContactPhase::kLost);
  EXPECT_EQ(t - t_last_evidence, 550000);
  // rolling without compression does not regain (the trackball term is not used after a loss)
  for (int i = 0; i < 20; ++i) {
    t += kTickUs;
    counts += 500;
    EXPECT_EQ(detector.Update(t, Joint(t, 0.0), Ball(t, counts, 0)), ContactEvent::kNone)
        << "regained from trackball motion alone";
  }
  // compression held > 0.25 s regains: first true tick + 0.3 s
  const int regain_tick =
      TicksUntil(&detector, t + kTickUs, 40, -0.002, ContactEvent::kContactRegained, counts, 0);
  EXPECT_EQ(regain_tick, 6) << "regain 0.3 s after the compression returned (ticks)";
  EXPECT_TRUE(detector.in_contact());
}

}  // namespace
}  // namespace tacsim::control
