// The onboard control, in contact on the path: the mission planner tick (20 Hz), the position loop
// (100 Hz), the attitude and rate loops with the mixer (500 Hz), the mixer alone, and one tick
// where all of them are due (with the mocap/gyro state filter). The planner replays inputs
// recorded from a kinematic stand-in world (tests/control/mission_fake_world.h) in FOLLOW, from
// a snapshot of the mission, so each iteration is one planner tick on realistic inputs.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "control/flight_controller.h"
#include "control/mission.h"
#include "control/state_filter.h"
#include "core/rotation.h"
#include "mission_fake_world.h"

namespace tacsim::control {
namespace {

constexpr int kRecordedTicks = 1200;  // 60 s of planner ticks in FOLLOW
constexpr int64_t kPlannerPeriodUs = 50000;

// A mission snapshot at the start of FOLLOW and the inputs of the ticks after it.
struct FollowRecording {
  Mission snapshot;
  std::vector<MissionInputs> inputs;
  bool ok = false;
};

FollowRecording RecordFollow() {
  MissionParams params;
  params.trajectory.type = "line";
  params.trajectory.length_m = 20.0;  // 200 s of path: the recording stays inside FOLLOW
  params.trajectory.speed_mps = 0.1;
  const EeGeometry geometry;
  const Eigen::Vector3d p_WB_start(0.0, 0.0, 0.16);
  const Eigen::Vector2d wall_point(0.0, 2.0);
  test::FakeWorld world(geometry, 5.0 * kDegToRad, wall_point, p_WB_start, kPi);
  world.lag = 0.3;
  Mission mission(params, geometry);
  mission.Reset(MakeApproachSetup(params, geometry, p_WB_start, kPi, wall_point, 0.0),
                world.Sense(0));
  int64_t t_us = kPlannerPeriodUs;
  for (; t_us < 300'000'000 && mission.state() != MissionState::kFollow; t_us += kPlannerPeriodUs) {
    world.Apply(mission.Step(world.Sense(t_us)));
  }
  FollowRecording recording{mission, {}, false};
  for (int i = 0; i < kRecordedTicks; ++i, t_us += kPlannerPeriodUs) {
    recording.inputs.push_back(world.Sense(t_us));
    world.Apply(mission.Step(recording.inputs.back()));
  }
  recording.ok = mission.state() == MissionState::kFollow;
  return recording;
}

// Vehicle states near a hover in front of the wall: a 2 cm circle, a few degrees of tilt.
std::vector<VehicleState> MakeStates() {
  std::vector<VehicleState> states(1000);
  for (size_t i = 0; i < states.size(); ++i) {
    const double phase = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(states.size());
    VehicleState& s = states[i];
    s.t_us = static_cast<int64_t>(i) * 2000;
    s.p_WB = Eigen::Vector3d(0.02 * std::cos(phase), 1.5 + 0.02 * std::sin(phase), 1.6);
    s.v_WB_W = Eigen::Vector3d(-0.05 * std::sin(phase), 0.05 * std::cos(phase), 0.0);
    s.q_WB = Eigen::Quaterniond(Rz(kPi) * Rx(0.05 * std::sin(phase)) * Ry(0.05));
    s.w_WB_B = Eigen::Vector3d(0.1 * std::cos(phase), 0.0, 0.02);
    s.valid = true;
  }
  return states;
}

PositionSetpoint HoverSetpoint() {
  PositionSetpoint setpoint;
  setpoint.p_WB = Eigen::Vector3d(0.0, 1.5, 1.6);
  setpoint.v_WB_W_ff = Eigen::Vector3d(0.1, 0.0, 0.0);
  setpoint.yaw_rad = kPi;
  return setpoint;
}

AirframeModel Airframe() {
  AirframeModel airframe;
  airframe.mass_kg = 2.3;
  return airframe;
}

void BM_MissionStepFollow(benchmark::State& state) {
  const FollowRecording recording = RecordFollow();
  if (!recording.ok) {
    state.SkipWithError("the stand-in flight left FOLLOW");
    return;
  }
  Mission mission = recording.snapshot;
  size_t i = 0;
  for (auto _ : state) {
    if (i == recording.inputs.size()) {
      state.PauseTiming();  // once per 1200 ticks
      mission = recording.snapshot;
      i = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(mission.Step(recording.inputs[i++]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MissionStepFollow);

void BM_FlightControllerPosition(benchmark::State& state) {
  FlightController controller(FlightControlParams{}, Airframe());
  const std::vector<VehicleState> states = MakeStates();
  const PositionSetpoint setpoint = HoverSetpoint();
  size_t i = 0;
  for (auto _ : state) {
    controller.UpdatePosition(states[i++ % states.size()], setpoint, 0.01);
    benchmark::DoNotOptimize(controller.attitude_setpoint());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FlightControllerPosition);

void BM_FlightControllerAttitude(benchmark::State& state) {
  FlightController controller(FlightControlParams{}, Airframe());
  const std::vector<VehicleState> states = MakeStates();
  controller.UpdatePosition(states[0], HoverSetpoint(), 0.01);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller.UpdateAttitude(states[i++ % states.size()], 0.002));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FlightControllerAttitude);

void BM_Mixer(benchmark::State& state) {
  const AirframeModel airframe = Airframe();
  const Mixer mixer(airframe.rotors, airframe.torque_coeff_m, airframe.max_thrust_n);
  std::vector<Eigen::Vector3d> torques_B(1000);
  for (size_t i = 0; i < torques_B.size(); ++i) {
    const double phase = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(torques_B.size());
    // up to 1.2 N m of roll: some commands saturate, as in a hard correction
    torques_B[i] = Eigen::Vector3d(1.2 * std::sin(phase), 0.3 * std::cos(phase), 0.05);
  }
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mixer.Mix(22.0, torques_B[i++ % torques_B.size()]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Mixer);

// a physics tick where every onboard control task is due: state filter (mocap, gyro), planner,
// position loop, attitude and rate loops with the mixer
void BM_ControlTickAllDue(benchmark::State& state) {
  const FollowRecording recording = RecordFollow();
  if (!recording.ok) {
    state.SkipWithError("the stand-in flight left FOLLOW");
    return;
  }
  Mission mission = recording.snapshot;
  MocapStateFilter filter(FlightControlParams{}.velocity_filter_hz);
  FlightController controller(FlightControlParams{}, Airframe());
  PositionSetpoint setpoint;
  size_t i = 0;
  for (auto _ : state) {
    if (i == recording.inputs.size()) {
      state.PauseTiming();
      mission = recording.snapshot;
      i = 0;
      state.ResumeTiming();
    }
    const MissionInputs& in = recording.inputs[i++];
    filter.OnGyro(in.t_us, Eigen::Vector3d(0.01, -0.02, 0.005));
    filter.OnMocap(in.body);
    const MissionOutput out = mission.Step(in);
    setpoint.p_WB = out.p_WB_des;
    setpoint.v_WB_W_ff = out.v_WB_ff_mps;
    setpoint.yaw_rad = out.yaw_des_rad;
    controller.UpdatePosition(filter.state(), setpoint, 0.01);
    benchmark::DoNotOptimize(controller.UpdateAttitude(filter.state(), 0.002));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ControlTickAllDue);

}  // namespace
}  // namespace tacsim::control
