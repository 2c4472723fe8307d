#pragma once
// Test rig: the plant flown by the flight controller with ideal state feedback from truth at the
// controller rates (no sensor models), for hover and step-response checks.

#include <functional>
#include <vector>

#include "control/flight_controller.h"
#include "sim/simulation.h"
#include "sim/vehicle_plant.h"

namespace tacsim::sim::testing {

inline ModelSpec DefaultSpec() {
  ModelSpec spec;
  return spec;
}

class FlightRig {
 public:
  explicit FlightRig(const ModelSpec& spec, control::FlightControlParams params = {})
      : spec_(spec), plant_(spec), controller_(params, MakeAirframe(plant_, spec.vehicle)) {
    position_period_ = spec.physics.rate_hz / static_cast<int>(params.position_rate_hz);
    attitude_period_ = spec.physics.rate_hz / static_cast<int>(params.attitude_rate_hz);
  }

  /// Flies for `duration_s`; `on_tick` sees every tick's truth. Returns false on divergence.
  bool Fly(const control::PositionSetpoint& setpoint, double duration_s,
           const std::function<void(const Truth&)>& on_tick = {}) {
    const Tick end = tick_ + static_cast<Tick>(duration_s * spec_.physics.rate_hz);
    const double dt_s = 1.0 / spec_.physics.rate_hz;
    for (; tick_ < end; ++tick_) {
      if (!plant_.BeginTick(tick_)) return false;
      const Truth& truth = plant_.truth();
      control::VehicleState state;
      state.t_us = truth.t_us;
      state.p_WB = truth.p_WB;
      state.v_WB_W = truth.v_WB_W;
      state.q_WB = truth.q_WB;
      state.w_WB_B = truth.w_WB_B;
      state.valid = true;
      if (tick_ % position_period_ == 0) {
        controller_.UpdatePosition(state, setpoint, position_period_ * dt_s);
      }
      if (tick_ % attitude_period_ == 0) {
        const control::RotorCommand command =
            controller_.UpdateAttitude(state, attitude_period_ * dt_s);
        for (int i = 0; i < 4; ++i) command_[i] = command.thrust_n[i];
      }
      if (on_tick) on_tick(truth);
      if (!plant_.EndTick(command_)) return false;
    }
    return true;
  }

  VehiclePlant& plant() { return plant_; }
  control::FlightController& controller() { return controller_; }

 private:
  ModelSpec spec_;
  VehiclePlant plant_;
  control::FlightController controller_;
  int position_period_ = 10;
  int attitude_period_ = 2;
  std::array<double, 4> command_{0, 0, 0, 0};
  Tick tick_ = 0;
};

}  // namespace tacsim::sim::testing
