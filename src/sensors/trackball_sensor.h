#pragma once
// Optical trackball (ATEG X19 / X13) seen through the Linux mouse driver: counts from the ball's
// rotation relative to the plate (never from the contact-point displacement), accumulated and
// quantised with the remainder carried, published as cumulative counts at the driver rate.

#include <cstdint>

#include "core/rng.h"
#include "core/samples.h"
#include "core/time.h"
#include "core/truth.h"
#include "sensors/sensor_faults.h"
#include "sensors/sensor_params.h"

namespace tacsim::sensors {

/// One trackball. Each physics tick it takes the ball-joint orientation q_PBall (ball in the plate
/// frame P: x_P left, z_P up, the wall at -y_P), forms the per-step rotation
/// dtheta_P = Log(q_now * q_prev^-1) and the surface travel at the optical sensor, which looks at
/// the back of the ball (point r e_y): dtheta x (r e_y) = r (-dtheta_z, 0, dtheta_x). So
/// travel_x = -r dtheta_z and travel_z = r dtheta_x, in the O axes (x_O left, z_O up); rolling the
/// plate along +x_O (+z_O) on the wall gives positive counts_x (counts_z). Spin about the wall
/// normal is invisible to the sensor.
///
/// Per step, in order: optional tracking-speed saturation (travel scaled to max_speed_mps),
/// optional random-walk travel noise, the sensor gain scale_factor, the fault hook's
/// increment_scale, then conversion to counts (N / (pi D) per metre) into a double accumulator. The
/// integer cumulative count is round(accumulator), so the quantisation error stays within half a
/// count forever.
///
/// With packet_clamp on, the driver receives the counts in mouse packets at packet_rate_hz, each
/// clamped to +-127; counts beyond the clamp are lost, not carried (removed from the accumulator).
/// With it off, the driver sees the counts every tick. Samples are published at rate_hz (ticks 0,
/// P, 2P, ...) as cumulative counts since the last Reset/ZeroCounts.
class TrackballSensor {
 public:
  /// @param ball_index 0 = the 19 mm sensing ball (counts_per_rev, ball_diameter_m, truth.ball[0],
  ///   stream kTrackball), 1 = the 13 mm second ball (second_counts_per_rev,
  ///   second_ball_diameter_m, truth.ball[1], stream kTrackballSecond).
  /// Throws std::invalid_argument on a bad index, bad parameters or a rate that does not divide
  /// the physics rate.
  TrackballSensor(const TrackballParams& params, int ball_index, int64_t physics_rate_hz,
                  uint64_t seed);

  /// Back to the just-constructed state (counts zero, random stream restarted; the next Update
  /// only takes the reference orientation).
  void Reset();

  /// The driver's setZero service: cumulative counts restart at zero; motion history is kept.
  void ZeroCounts();

  /// Advances one physics tick; returns true and fills `sample` when a sample is published
  /// (`sample` is untouched otherwise).
  bool Update(const Truth& truth, Tick tick, TrackballSample* sample,
              const TrackballFaults& faults = {});

  /// Publish schedule on the physics clock.
  const Rate& rate() const { return publish_rate_; }
  /// Nominal scale pi D / N [m/count].
  double meters_per_count() const { return 1.0 / counts_per_m_; }
  int ball_index() const { return ball_index_; }
  /// Counts the driver has received so far (before the publish-rate sampling).
  int64_t driver_counts_x() const { return driver_x_; }
  int64_t driver_counts_z() const { return driver_z_; }
  /// Counts lost to the packet clamp since Reset.
  int64_t clamp_lost_counts() const { return clamp_lost_; }

 private:
  void DeliverPacket();

  TrackballParams params_;
  int ball_index_;
  TickClock clock_;
  Rate publish_rate_;
  Rate packet_rate_;
  uint64_t seed_;
  double radius_m_;
  double counts_per_m_;
  double max_step_travel_m_;  // 0 = unlimited

  RandomStream rng_;
  bool has_prev_ = false;
  Eigen::Quaterniond q_PBall_prev_ = Eigen::Quaterniond::Identity();
  double accum_x_ = 0.0;  // counts seen by the optical sensor, not yet quantised
  double accum_z_ = 0.0;
  int64_t driver_x_ = 0;  // integer counts delivered to the driver
  int64_t driver_z_ = 0;
  int64_t clamp_lost_ = 0;
};

}  // namespace tacsim::sensors
