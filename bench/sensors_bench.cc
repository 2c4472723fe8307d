// The sensor models, per physics tick (1 kHz), on a ball rolling along the wall at 0.1 m/s
// (tests/sensors/synthetic_truth.h): the whole suite (both trackballs, joint encoders, both IMUs
// with their attitude filters, body and wall mocap), and each model alone. A model that
// publishes at a lower rate is timed per tick, so its figure is the average over its schedule.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rotation.h"
#include "sensors/sensor_suite.h"
#include "synthetic_truth.h"

namespace tacsim::sensors {
namespace {

constexpr int kTraceTicks = 2000;  // 2 s; cycled

// The per-tick truth of a rolling contact: ball orientations and body position.
struct TruthTrace {
  std::vector<Eigen::Quaterniond> q_PBall;
  std::vector<Eigen::Vector3d> p_WB;
};

TruthTrace MakeTrace() {
  const Eigen::Matrix3d R_WP = testing::PlateOnWall(0.0, 0.1);
  testing::RollingBall ball(R_WP, 0.0095);
  TruthTrace trace;
  for (int i = 0; i < kTraceTicks; ++i) {
    ball.Step(ball.WorldVelocity(0.1, 0.02));
    trace.q_PBall.push_back(ball.q_PBall());
    trace.p_WB.push_back(Eigen::Vector3d(1e-4 * i, 1.5, 1.6));
  }
  return trace;
}

// the scenario defaults plus the options that cost time: travel noise, packet clamp, speed limit,
// mocap latency and noise
SensorParams BenchParams() {
  SensorParams params;
  params.trackball.packet_clamp = true;
  params.trackball.max_speed_mps = 1.0;
  params.trackball.travel_noise_m_per_sqrtm = 1e-3;
  params.ee_imu.gyro_noise_density = 1e-3;
  params.mocap.latency_s = 0.005;
  params.mocap.position_noise_m = 1e-4;
  params.mocap.angle_noise_deg = 0.05;
  return params;
}

// Advances `truth` to `tick` from the trace.
void SetTruth(const TruthTrace& trace, Tick tick, Truth* truth) {
  const size_t i = static_cast<size_t>(tick % kTraceTicks);
  testing::SetTime(tick, truth);
  truth->ball[0].q_PBall = trace.q_PBall[i];
  truth->ball[1].q_PBall = trace.q_PBall[i];
  truth->ball[0].in_contact = true;
  truth->p_WB = trace.p_WB[i];
}

// Runs `update(truth, tick)` once per iteration on consecutive ticks.
template <typename Update>
void TimePerTick(benchmark::State& state, Update update) {
  const TruthTrace trace = MakeTrace();
  Truth truth = testing::RestingTruth(testing::PlateOnWall(0.0, 0.1));
  Tick tick = 0;
  for (auto _ : state) {
    SetTruth(trace, tick, &truth);
    update(truth, tick);
    ++tick;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_SensorSuiteTick(benchmark::State& state) {
  SensorSuite suite(BenchParams(), testing::kPhysicsRateHz, 1);
  const SensorFaults faults;
  TimePerTick(state, [&](const Truth& truth, Tick tick) {
    suite.Update(truth, tick, faults);
    benchmark::DoNotOptimize(suite.latest());
  });
}
BENCHMARK(BM_SensorSuiteTick);

void BM_TrackballTick(benchmark::State& state) {
  TrackballSensor sensor(BenchParams().trackball, 0, testing::kPhysicsRateHz, 1);
  TrackballSample sample;
  TimePerTick(state, [&](const Truth& truth, Tick tick) {
    benchmark::DoNotOptimize(sensor.Update(truth, tick, &sample));
  });
}
BENCHMARK(BM_TrackballTick);

void BM_JointEncoderTick(benchmark::State& state) {
  JointEncoderSensor sensor(BenchParams().encoders, testing::kPhysicsRateHz, 1);
  JointSample sample;
  TimePerTick(state, [&](const Truth& truth, Tick tick) {
    benchmark::DoNotOptimize(sensor.Update(truth, tick, &sample));
  });
}
BENCHMARK(BM_JointEncoderTick);

void BM_ImuWithAttitudeFilterTick(benchmark::State& state) {
  const SensorParams params = BenchParams();
  ImuSensor imu(params.ee_imu, ImuSite::kEndEffector, testing::kPhysicsRateHz, 1);
  AttitudeFilter filter(params.ee_imu);
  ImuSample sample;
  AttitudeSample attitude;
  TimePerTick(state, [&](const Truth& truth, Tick tick) {
    if (imu.Update(truth, tick, &sample)) filter.Update(sample, &attitude);
    benchmark::DoNotOptimize(attitude);
  });
}
BENCHMARK(BM_ImuWithAttitudeFilterTick);

void BM_MocapTick(benchmark::State& state) {
  MocapSensor sensor(BenchParams().mocap, MocapTarget::kBody, testing::kPhysicsRateHz, 1);
  MocapSample sample;
  TimePerTick(state, [&](const Truth& truth, Tick tick) {
    benchmark::DoNotOptimize(sensor.Update(truth, tick, &sample));
  });
}
BENCHMARK(BM_MocapTick);

}  // namespace
}  // namespace tacsim::sensors
