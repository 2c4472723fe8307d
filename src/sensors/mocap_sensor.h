#pragma once
// Motion capture (OptiTrack NatNet) of one rigid body: asynchronous to the physics clock, with
// latency and Gaussian pose noise.

#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "core/samples.h"
#include "core/time.h"
#include "core/truth.h"
#include "sensors/sensor_faults.h"
#include "sensors/sensor_params.h"

namespace tacsim::sensors {

/// Which rigid body a MocapSensor tracks.
enum class MocapTarget {
  kBody,  ///< the UAV body B (Truth::p_WB, q_WB), stream kMocapBody
  kWall,  ///< the wall (Truth::p_W_wall, q_W_wall), stream kMocapWall
};

/// Frame k is stamped t_k = k / rate_hz (AsyncRate, whole microseconds). Its pose is the truth at
/// t_k, interpolated between the two physics ticks around it (linear position, slerp orientation),
/// plus noise: p += N(0, position_noise_m^2 I) per axis, q <- Exp(dr_W) q with
/// dr_W ~ N(0, angle_noise^2 I) (a small world-frame rotation). The frame becomes visible at the
/// first tick at or after t_k + latency_s; the sample's t_us is t_k. If several frames become
/// visible in one tick (a physics rate below the mocap rate), the newest is returned.
class MocapSensor {
 public:
  /// Throws std::invalid_argument on a non-positive rate or negative latency or noise.
  MocapSensor(const MocapParams& params, MocapTarget target, int64_t physics_rate_hz,
              uint64_t seed);

  /// Back to the just-constructed state. The first Update after it starts with the first frame
  /// stamped at or after that tick's time.
  void Reset();

  /// Advances one physics tick; returns true and fills `sample` when a frame becomes visible
  /// (untouched otherwise).
  bool Update(const Truth& truth, Tick tick, MocapSample* sample, const MocapFaults& faults = {});

  const AsyncRate& rate() const { return rate_; }
  MocapTarget target() const { return target_; }
  /// Delivery latency [us].
  int64_t latency_us() const { return latency_us_; }

 private:
  struct Frame {
    int64_t stamp_us = 0;
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    Eigen::Quaterniond q_W = Eigen::Quaterniond::Identity();
  };

  void Capture(int64_t stamp_us, int64_t t_now_us, const Eigen::Vector3d& p_now,
               const Eigen::Quaterniond& q_now);

  MocapParams params_;
  MocapTarget target_;
  TickClock clock_;
  AsyncRate rate_;
  uint64_t seed_;
  int64_t latency_us_;
  double angle_noise_rad_;

  RandomStream rng_;
  bool started_ = false;
  int64_t next_frame_ = 0;
  int64_t prev_t_us_ = 0;
  Eigen::Vector3d p_prev_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_prev_ = Eigen::Quaterniond::Identity();
  // frames in flight (captured, not yet visible): a ring buffer sized at construction
  std::vector<Frame> pending_;
  size_t pending_head_ = 0;
  size_t pending_count_ = 0;
};

}  // namespace tacsim::sensors
