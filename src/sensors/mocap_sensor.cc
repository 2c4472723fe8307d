#include "sensors/mocap_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/rotation.h"
#include "sensors/sensor_rate.h"
#include "sensors/sensor_rules.h"
#include "sensors/so3.h"

namespace tacsim::sensors {

MocapSensor::MocapSensor(const MocapParams& params, MocapTarget target, int64_t physics_rate_hz,
                         uint64_t seed)
    : params_(params), target_(target), clock_(MakeTickClock(physics_rate_hz)), seed_(seed) {
  RuleCheck rules("sensors.mocap.");
  CheckRules(params, &rules);
  rules.ThrowIfBroken();
  rate_.rate_hz = params.rate_hz;
  latency_us_ = RoundToInt(params.latency_s * 1e6);
  angle_noise_rad_ = params.angle_noise_deg * kDegToRad;
  // frames in flight: those within one latency plus one physics step, with margin
  const double in_flight = (params.latency_s + clock_.dt_s()) * params.rate_hz;
  pending_.resize(static_cast<size_t>(std::ceil(in_flight)) + 4);
  Reset();
}

void MocapSensor::Reset() {
  rng_ = RandomStream(seed_,
                      target_ == MocapTarget::kBody ? StreamId::kMocapBody : StreamId::kMocapWall);
  started_ = false;
  next_frame_ = 0;
  prev_t_us_ = 0;
  p_prev_.setZero();
  q_prev_.setIdentity();
  pending_head_ = 0;
  pending_count_ = 0;
}

void MocapSensor::Capture(int64_t stamp_us, int64_t t_now_us, const Eigen::Vector3d& p_now,
                          const Eigen::Quaterniond& q_now) {
  // truth at the stamp, interpolated between the previous and the current tick
  const int64_t span_us = t_now_us - prev_t_us_;
  const double alpha =
      span_us > 0 ? std::clamp(static_cast<double>(stamp_us - prev_t_us_) / span_us, 0.0, 1.0)
                  : 1.0;
  Frame frame;
  frame.stamp_us = stamp_us;
  frame.p_W = p_prev_ + alpha * (p_now - p_prev_);
  frame.q_W = q_prev_.slerp(alpha, q_now);
  // fixed draw order: position x y z, then rotation x y z; a noise-free capture draws nothing
  const bool noisy = params_.position_noise_m > 0.0 || angle_noise_rad_ > 0.0;
  const auto draw = [&] { return noisy ? rng_.Normal() : 0.0; };
  const double nx = draw(), ny = draw(), nz = draw();
  const double rx = draw(), ry = draw(), rz = draw();
  frame.p_W += params_.position_noise_m * Eigen::Vector3d(nx, ny, nz);
  frame.q_W =
      (QuaternionFromRotationVector(angle_noise_rad_ * Eigen::Vector3d(rx, ry, rz)) * frame.q_W)
          .normalized();
  if (pending_count_ == pending_.size()) {
    // cannot happen with the sizing above; keep the newest frames if it ever does
    pending_head_ = (pending_head_ + 1) % pending_.size();
    --pending_count_;
  }
  pending_[(pending_head_ + pending_count_) % pending_.size()] = frame;
  ++pending_count_;
}

bool MocapSensor::Update(const Truth& truth, Tick tick, MocapSample* sample,
                         const MocapFaults& faults) {
  const bool body = target_ == MocapTarget::kBody;
  const Eigen::Vector3d& p_now = body ? truth.p_WB : truth.p_W_wall;
  const Eigen::Quaterniond q_now = (body ? truth.q_WB : truth.q_W_wall).normalized();
  const int64_t t_now_us = clock_.ToMicros(tick);
  if (!started_) {
    // first frame: the first stamp at or after now
    next_frame_ =
        static_cast<int64_t>(std::floor(1e-6 * static_cast<double>(t_now_us) * params_.rate_hz));
    while (next_frame_ > 0 && rate_.StampMicros(next_frame_ - 1) >= t_now_us) --next_frame_;
    while (rate_.StampMicros(next_frame_) < t_now_us) ++next_frame_;
    prev_t_us_ = t_now_us;
    p_prev_ = p_now;
    q_prev_ = q_now;
    started_ = true;
  }
  while (rate_.StampMicros(next_frame_) <= t_now_us) {
    Capture(rate_.StampMicros(next_frame_), t_now_us, p_now, q_now);
    ++next_frame_;
  }
  prev_t_us_ = t_now_us;
  p_prev_ = p_now;
  q_prev_ = q_now;

  bool delivered = false;
  Frame newest;
  while (pending_count_ > 0 && pending_[pending_head_].stamp_us + latency_us_ <= t_now_us) {
    newest = pending_[pending_head_];
    delivered = true;
    pending_head_ = (pending_head_ + 1) % pending_.size();
    --pending_count_;
  }
  if (!delivered || faults.drop_sample) return false;
  sample->t_us = newest.stamp_us;
  sample->p_W = newest.p_W;
  sample->q_W = newest.q_W;
  return true;
}

}  // namespace tacsim::sensors
