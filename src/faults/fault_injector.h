#pragma once
// The run's fault schedule: which faults are active at a tick, their per-sample draws, and what
// they ask of the sensor models (sensors::SensorFaults) and of the physics (PhysicsFaults).
//
// Windows are [start_s, end_s) on the physics tick clock (end_s < 0 = to the end of the run),
// counted from the fault's anchor: tick 0, or the tick MarkAnchor reports for the first stable
// contact or the path start (a window whose anchor has not happened is closed).
// Each fault i draws from its own stream RandomStream(seed, kFaultBase + i), and only at the
// ticks where its kind of sample exists, so adding a fault or changing one's probability never
// shifts another's draws:
//   tick_loss             one draw per physics step: the sensing ball's count increment of that
//                         step is lost (increment_scale 0), never carried
//   sample_drop           one draw per trackball publish tick: that 20 Hz sample is not sent
//                         (cumulative counts: the next sample carries the distance)
//   encoder_read_failure  one draw per joint-message publish tick: the rotary read returns raw 0
// contact_loss and sensor_bias act for the whole window; slip runs its traction-loss cycle
// (slip_duty_cycle.h) from the window's start on the balls it names. Overlapping faults combine:
// increment scales multiply, biases and forces add, the strongest slip of a ball wins, drops OR.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/time.h"
#include "faults/fault_rules.h"
#include "faults/fault_spec.h"
#include "faults/fault_type.h"
#include "faults/physics_faults.h"
#include "faults/slip_duty_cycle.h"
#include "sensors/sensor_faults.h"

namespace tacsim::faults {

/// Which samples are published at a tick (from the sensor models' schedules).
struct SampleSchedule {
  bool trackball_due = false;  ///< X19 sample tick
  bool joints_due = false;     ///< Teensy joint-message tick
};

/// A fault that started or stopped at a tick.
struct FaultTransition {
  int index = -1;        ///< position in the scenario's `faults:` list
  bool started = false;  ///< true = start, false = stop
  int64_t hits = 0;      ///< stop: draws that hit inside the window (per-sample faults)
};

class FaultInjector {
 public:
  static constexpr int kMaxFaults = faults::kMaxFaults;  ///< fault_rules.h

  /// Throws std::invalid_argument with the first broken rule of the schedule (fault_rules.h).
  FaultInjector(const std::vector<FaultSpec>& specs, int64_t physics_rate_hz, uint64_t seed);

  /// Back to the just-constructed state (streams restarted, nothing active).
  void Reset();

  /// The anchor event happened at `tick` (the first call per anchor counts; kRun is tick 0).
  /// Windows anchored to it open from the next Update on.
  void MarkAnchor(FaultAnchor anchor, Tick tick);

  /// Advances to `tick` (call once per tick, increasing): opens and closes windows, draws the
  /// per-sample faults, and fills sensor_faults(), physics_faults(), active_flags() and the
  /// transitions of this tick. Allocation-free.
  void Update(Tick tick, const SampleSchedule& due);

  /// Closes every window still open (end of run); the transitions are then those stops.
  void StopAll();

  const sensors::SensorFaults& sensor_faults() const { return sensor_faults_; }
  const PhysicsFaults& physics_faults() const { return physics_faults_; }
  /// Bit i: fault i's window is open.
  uint32_t active_flags() const { return active_flags_; }

  int transition_count() const { return transition_count_; }
  const FaultTransition& transition(int k) const { return transitions_[k]; }

  int size() const { return static_cast<int>(entries_.size()); }
  FaultType type(int index) const { return entries_[index].type; }
  /// Draws that hit so far (tick_loss: lost steps, sample_drop: dropped samples,
  /// encoder_read_failure: failed reads).
  int64_t hits(int index) const { return entries_[index].hits; }

  /// Text for an events.csv row, e.g. "faults[0] slip severity=0.5 ball=x19 period_s=0.2".
  /// Allocates: call at transitions only.
  std::string Describe(const FaultTransition& transition) const;

 private:
  struct Entry {
    FaultSpec spec;
    FaultType type = FaultType::kSlip;
    FaultAnchor anchor = FaultAnchor::kRun;
    Tick start_offset = 0;  // ticks after the anchor
    Tick end_offset = 0;    // exclusive; max = end of run
    SlipDutyCycle slip;
    FaultBall ball = FaultBall::kX19;
    Tick window_start = 0;  // tick the window last opened (slip cycle phase)
    RandomStream rng;
    bool active = false;
    int64_t hits = 0;
  };

  void AddTransition(int index, bool started);

  std::vector<Entry> entries_;
  std::array<Tick, kFaultAnchorCount> anchor_tick_{};  // kNoAnchor until the event happens
  uint64_t seed_ = 0;
  sensors::SensorFaults sensor_faults_;
  PhysicsFaults physics_faults_;
  uint32_t active_flags_ = 0;
  std::array<FaultTransition, kMaxFaults> transitions_;
  int transition_count_ = 0;
};

}  // namespace tacsim::faults
