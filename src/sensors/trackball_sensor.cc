#include "sensors/trackball_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/rotation.h"
#include "core/test_defect.h"
#include "sensors/sensor_rate.h"
#include "sensors/sensor_rules.h"
#include "sensors/so3.h"

namespace tacsim::sensors {
namespace {

constexpr int64_t kPacketLimitCounts = 127;

}  // namespace

TrackballSensor::TrackballSensor(const TrackballParams& params, int ball_index,
                                 int64_t physics_rate_hz, uint64_t seed)
    : params_(params),
      ball_index_(ball_index),
      clock_(MakeTickClock(physics_rate_hz)),
      publish_rate_(MakeSensorRate(params.rate_hz, physics_rate_hz, "sensors.trackball.rate_hz")),
      seed_(seed) {
  if (ball_index != 0 && ball_index != 1) {
    throw std::invalid_argument("trackball index must be 0 or 1, got " +
                                std::to_string(ball_index));
  }
  RuleCheck rules("sensors.trackball.");
  CheckRules(params, &rules);
  rules.ThrowIfBroken();
  const int counts_per_rev = ball_index == 0 ? params.counts_per_rev : params.second_counts_per_rev;
  const double diameter_m =
      ball_index == 0 ? params.ball_diameter_m : params.second_ball_diameter_m;
  packet_rate_ = params.packet_clamp ? MakeSensorRate(params.packet_rate_hz, physics_rate_hz,
                                                      "sensors.trackball.packet_rate_hz")
                                     : Rate{};
  radius_m_ = 0.5 * diameter_m;
  counts_per_m_ = static_cast<double>(counts_per_rev) / (kPi * diameter_m);
  max_step_travel_m_ = params.max_speed_mps * clock_.dt_s();
  Reset();
}

void TrackballSensor::Reset() {
  rng_ = RandomStream(seed_, ball_index_ == 0 ? StreamId::kTrackball : StreamId::kTrackballSecond);
  has_prev_ = false;
  q_PBall_prev_.setIdentity();
  accum_x_ = accum_z_ = 0.0;
  driver_x_ = driver_z_ = 0;
  clamp_lost_ = 0;
}

void TrackballSensor::ZeroCounts() {
  // the driver zeroes its integer sums; counts still inside the sensor arrive later
  accum_x_ -= static_cast<double>(driver_x_);
  accum_z_ -= static_cast<double>(driver_z_);
  driver_x_ = driver_z_ = 0;
}

bool TrackballSensor::Update(const Truth& truth, Tick tick, TrackballSample* sample,
                             const TrackballFaults& faults) {
  const Eigen::Quaterniond q_PBall = truth.ball[ball_index_].q_PBall.normalized();
  // the noise is drawn every tick so that the stream does not depend on the motion; a noise-free
  // ball draws nothing (its stream is its own, and nothing else reads it)
  const bool noisy = params_.travel_noise_m_per_sqrtm > 0.0;
  const double noise_x = noisy ? rng_.Normal() : 0.0;
  const double noise_z = noisy ? rng_.Normal() : 0.0;
  if (has_prev_) {
    // per-step rotation of the ball relative to the plate, expressed in P
    const Eigen::Vector3d dtheta_P = RotationVector(q_PBall * q_PBall_prev_.conjugate());
    // surface travel at the sensor point r e_y: dtheta x (r e_y) = r (-dtheta_z, 0, dtheta_x)
    double travel_x_m = -radius_m_ * dtheta_P.z();
    double travel_z_m = radius_m_ * dtheta_P.x();
    const double travel_m = std::hypot(travel_x_m, travel_z_m);
    if (max_step_travel_m_ > 0.0 && travel_m > max_step_travel_m_) {
      // saturation: the optical sensor tracks at most max_speed_mps
      const double k = max_step_travel_m_ / travel_m;
      travel_x_m *= k;
      travel_z_m *= k;
    }
    if (noisy) {
      // random walk in travel: the variance grows with the distance rolled
      const double sigma_m =
          params_.travel_noise_m_per_sqrtm * std::sqrt(std::hypot(travel_x_m, travel_z_m));
      travel_x_m += sigma_m * noise_x;
      travel_z_m += sigma_m * noise_z;
    }
    const bool tick_loss_ignored =
        faults.increment_scale == 0.0 &&
        core::TestDefectActive(core::TestDefect::kTickLossEffectDisabled);
    const double increment_scale = tick_loss_ignored ? 1.0 : faults.increment_scale;
    const double gain = params_.scale_factor * increment_scale * counts_per_m_;
    accum_x_ += gain * travel_x_m;
    accum_z_ += gain * travel_z_m;
    if (core::TestDefectActive(core::TestDefect::kTrackballRemainderDropped)) {
      accum_x_ = std::trunc(accum_x_);
      accum_z_ = std::trunc(accum_z_);
    }
  }
  q_PBall_prev_ = q_PBall;
  has_prev_ = true;

  if (!params_.packet_clamp) {
    driver_x_ = RoundToInt(accum_x_);
    driver_z_ = RoundToInt(accum_z_);
  } else if (packet_rate_.Due(tick)) {
    DeliverPacket();
  }

  const bool drop =
      faults.drop_sample && !core::TestDefectActive(core::TestDefect::kSampleDropEffectDisabled);
  if (!publish_rate_.Due(tick) || drop) return false;
  sample->t_us = clock_.ToMicros(tick);
  sample->counts_x = driver_x_;
  sample->counts_z = driver_z_;
  return true;
}

void TrackballSensor::DeliverPacket() {
  const auto deliver = [this](double* accum, int64_t* driver) {
    const int64_t delta = RoundToInt(*accum) - *driver;
    const int64_t sent = std::clamp(delta, -kPacketLimitCounts, kPacketLimitCounts);
    // counts beyond the clamp are lost, not carried
    *accum -= static_cast<double>(delta - sent);
    clamp_lost_ += delta > sent ? delta - sent : sent - delta;
    *driver += sent;
  };
  deliver(&accum_x_, &driver_x_);
  deliver(&accum_z_, &driver_z_);
}

}  // namespace tacsim::sensors
