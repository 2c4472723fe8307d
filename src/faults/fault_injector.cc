#include "faults/fault_injector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/test_defect.h"

namespace tacsim::faults {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr Tick kNoAnchor = -1;
constexpr Tick kEndOfRun = std::numeric_limits<Tick>::max();

Tick SecondsToTick(double t_s, int64_t physics_rate_hz) {
  return static_cast<Tick>(std::llround(t_s * static_cast<double>(physics_rate_hz)));
}

std::string Num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

}  // namespace

FaultInjector::FaultInjector(const std::vector<FaultSpec>& specs, int64_t physics_rate_hz,
                             uint64_t seed)
    : seed_(seed) {
  RuleCheck rules("faults");
  CheckRules(specs, &rules);
  rules.ThrowIfBroken();
  if (physics_rate_hz <= 0) throw std::invalid_argument("faults: physics rate must be > 0");
  entries_.reserve(specs.size());
  for (const FaultSpec& spec : specs) {
    Entry entry;
    entry.spec = spec;
    entry.type = ParseFaultType(spec.type);
    entry.anchor = ParseFaultAnchor(spec.anchor.empty() ? "run" : spec.anchor);
    entry.start_offset = SecondsToTick(std::max(0.0, spec.start_s), physics_rate_hz);
    entry.end_offset = spec.end_s < 0.0 ? kEndOfRun : SecondsToTick(spec.end_s, physics_rate_hz);
    // a window shorter than a tick still lasts one tick, so it starts and stops once
    if (entry.end_offset <= entry.start_offset) entry.end_offset = entry.start_offset + 1;
    if (entry.type == FaultType::kSlip) {
      entry.slip = SlipDutyCycle(spec.severity, physics_rate_hz);
      entry.ball = ParseFaultBall(spec.ball.empty() ? "x19" : spec.ball);
    }
    entries_.push_back(entry);
  }
  Reset();
}

void FaultInjector::Reset() {
  for (size_t i = 0; i < entries_.size(); ++i) {
    Entry& entry = entries_[i];
    entry.rng = RandomStream(seed_, static_cast<uint64_t>(StreamId::kFaultBase) + i);
    entry.active = false;
    entry.hits = 0;
  }
  anchor_tick_.fill(kNoAnchor);
  anchor_tick_[static_cast<int>(FaultAnchor::kRun)] = 0;
  sensor_faults_ = sensors::SensorFaults{};
  physics_faults_ = PhysicsFaults{};
  active_flags_ = 0;
  transition_count_ = 0;
}

void FaultInjector::MarkAnchor(FaultAnchor anchor, Tick tick) {
  Tick& anchor_tick = anchor_tick_[static_cast<int>(anchor)];
  if (anchor_tick == kNoAnchor) anchor_tick = tick;
}

void FaultInjector::AddTransition(int index, bool started) {
  FaultTransition& t = transitions_[transition_count_++];
  t.index = index;
  t.started = started;
  t.hits = entries_[index].hits;
}

void FaultInjector::Update(Tick tick, const SampleSchedule& due) {
  transition_count_ = 0;
  sensor_faults_ = sensors::SensorFaults{};
  physics_faults_ = PhysicsFaults{};
  active_flags_ = 0;
  double slip_severity[2] = {0.0, 0.0};  // the strongest open slip window per ball
  for (int i = 0; i < size(); ++i) {
    Entry& entry = entries_[i];
    const Tick anchor_tick = anchor_tick_[static_cast<int>(entry.anchor)];
    const Tick since_anchor = tick - anchor_tick;
    const bool active = anchor_tick != kNoAnchor && since_anchor >= entry.start_offset &&
                        (entry.end_offset == kEndOfRun || since_anchor < entry.end_offset);
    if (active != entry.active) {
      entry.active = active;
      if (active) entry.window_start = tick;
      AddTransition(i, active);
    }
    if (!active) continue;
    active_flags_ |= 1u << i;
    const FaultSpec& spec = entry.spec;
    switch (entry.type) {
      case FaultType::kSlip: {
        // severity 0 never touches the model; the strongest slip of overlapping windows wins
        const bool lost = entry.slip.TractionLost(tick - entry.window_start);
        for (int b = 0; b < 2; ++b) {
          if (!Includes(entry.ball, b) || !(entry.slip.severity() > slip_severity[b])) continue;
          slip_severity[b] = entry.slip.severity();
          BallPhysicsOverride& ball = physics_faults_.ball[b];
          ball.active = lost && !core::TestDefectActive(core::TestDefect::kSlipNotInjected);
          ball.friction = 0.0;
          ball.damping_nmspr = kSlipBrakeNmspr;
        }
        break;
      }
      case FaultType::kTickLoss:
        if (entry.rng.Bernoulli(spec.probability)) {
          sensor_faults_.trackball[0].increment_scale = 0.0;
          ++entry.hits;
        }
        break;
      case FaultType::kSampleDrop:
        if (due.trackball_due && entry.rng.Bernoulli(spec.probability)) {
          sensor_faults_.trackball[0].drop_sample = true;
          ++entry.hits;
        }
        break;
      case FaultType::kEncoderReadFailure:
        if (due.joints_due && entry.rng.Bernoulli(spec.probability)) {
          sensor_faults_.joints.rotary_read_failure = true;
          ++entry.hits;
        }
        break;
      case FaultType::kContactLoss:
        physics_faults_.push_off_force_n += spec.push_force_n;
        break;
      case FaultType::kSensorBias:
        sensor_faults_.ee_imu.phi_bias_rad += spec.phi_bias_deg * kDegToRad;
        sensor_faults_.trackball[0].increment_scale *= 1.0 + spec.k_scale_error;
        break;
      case FaultType::kMocapDropout:
        sensor_faults_.mocap_body.link_down = true;
        sensor_faults_.mocap_wall.link_down = true;
        break;
    }
  }
}

void FaultInjector::StopAll() {
  transition_count_ = 0;
  for (int i = 0; i < size(); ++i) {
    if (!entries_[i].active) continue;
    entries_[i].active = false;
    AddTransition(i, false);
  }
  sensor_faults_ = sensors::SensorFaults{};
  physics_faults_ = PhysicsFaults{};
  active_flags_ = 0;
}

std::string FaultInjector::Describe(const FaultTransition& transition) const {
  const Entry& entry = entries_[transition.index];
  const FaultSpec& spec = entry.spec;
  std::string text = "faults[" + std::to_string(transition.index) + "] " + ToString(entry.type);
  if (!transition.started) {
    if (IsPerSample(entry.type)) text += " hits=" + std::to_string(transition.hits);
    return text;
  }
  switch (entry.type) {
    case FaultType::kSlip:
      text += " severity=" + Num(entry.slip.severity()) + " ball=" + ToString(entry.ball) +
              " period_s=" + Num(kSlipPeriodS);
      break;
    case FaultType::kTickLoss:
    case FaultType::kSampleDrop:
    case FaultType::kEncoderReadFailure:
      text += " probability=" + Num(spec.probability);
      break;
    case FaultType::kContactLoss:
      text += " push_force_n=" + Num(spec.push_force_n);
      break;
    case FaultType::kSensorBias:
      text +=
          " phi_bias_deg=" + Num(spec.phi_bias_deg) + " k_scale_error=" + Num(spec.k_scale_error);
      break;
    case FaultType::kMocapDropout:
      break;
  }
  return text;
}

}  // namespace tacsim::faults
