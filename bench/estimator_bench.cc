// TactileOdometry, one 20 Hz trackball sample with the inputs it holds (joints, EE and body
// attitude), on a realistic contact: the ball rolling along the wall at 0.1 m/s with a slight
// vertical wobble (about 36 counts per sample along x_O), d near -3 mm, theta and phi_IMU
// drifting by a degree. Args: median window (1 = off, 3 = the paper's median).
// BM_DualBallSample: the same with estimator.fusion = dual_ball, the X13 rolling beside it and the
// X19 slipping for the first half of every 0.2 s (the slip detector runs on every sample).
// BM_TactileInertialStep: the tactile-inertial filter's 500 Hz step.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "estimator/tactile_inertial_filter.h"
#include "estimator/tactile_odometry.h"

namespace tacsim::estimator {
namespace {

constexpr int kTraceSamples = 2400;  // 120 s at 20 Hz; the benchmark cycles through it
constexpr int64_t kSamplePeriodUs = 50000;
constexpr double kPi = 3.14159265358979323846;

struct SampleInputs {
  int64_t m_x = 0, m_z = 0;  // count increments of the sample
  double d_m = 0.0, theta_rad = 0.0, phi_rad = 0.0, theta_imu_rad = 0.0;
};

std::vector<SampleInputs> MakeTrace() {
  const double k_m_per_count = kPi * 0.019 / 425.0;
  std::vector<SampleInputs> trace(kTraceSamples);
  double carry_x = 0.0, carry_z = 0.0;
  for (int i = 0; i < kTraceSamples; ++i) {
    const double t_s = 0.05 * i;
    // travel of one sample in the O axes, quantised with the remainder carried
    carry_x += 0.1 * 0.05 / k_m_per_count;
    carry_z += 0.01 * std::sin(0.5 * t_s) * 0.05 / k_m_per_count;
    SampleInputs& s = trace[i];
    s.m_x = std::llround(carry_x);
    s.m_z = std::llround(carry_z);
    carry_x -= static_cast<double>(s.m_x);
    carry_z -= static_cast<double>(s.m_z);
    s.d_m = -0.003 + 0.0002 * std::sin(3.0 * t_s);
    s.theta_rad = 0.02 * std::sin(0.2 * t_s);
    s.phi_rad = 0.017 * std::sin(0.1 * t_s);
    s.theta_imu_rad = 0.05 + 0.005 * std::sin(0.3 * t_s);
  }
  return trace;
}

// the joint sample and the EE attitude of trace sample `s` at t_us
JointSample JointsOf(const SampleInputs& s, int64_t t_us) {
  JointSample joints;
  joints.t_us = t_us;
  joints.d_m = s.d_m;
  joints.theta_rad = s.theta_rad;
  return joints;
}

AttitudeSample AttitudeOf(const SampleInputs& s, int64_t t_us) {
  AttitudeSample attitude;
  attitude.t_us = t_us;
  attitude.phi_rad = s.phi_rad;
  attitude.theta_rad = s.theta_imu_rad;
  return attitude;
}

void BM_OdometrySample(benchmark::State& state) {
  EstimatorParams params;
  params.median_window = static_cast<int>(state.range(0));
  TactileOdometry odometry(params);
  const std::vector<SampleInputs> trace = MakeTrace();
  TrackballSample ball;
  EstimatorOutput out;
  odometry.OnTrackball(ball, &out);  // the baseline sample at t_c
  odometry.StartContact(0);
  int64_t k = 0;
  for (auto _ : state) {
    const SampleInputs& s = trace[k % kTraceSamples];
    ++k;
    const int64_t t_us = k * kSamplePeriodUs;
    const AttitudeSample attitude = AttitudeOf(s, t_us);
    odometry.OnJoints(JointsOf(s, t_us));
    odometry.OnEeAttitude(attitude);
    odometry.OnBodyAttitude(attitude);
    ball.t_us = t_us;
    ball.counts_x += s.m_x;
    ball.counts_z += s.m_z;
    odometry.OnTrackball(ball, &out);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OdometrySample)->ArgName("median_window")->Arg(1)->Arg(3);

void BM_DualBallSample(benchmark::State& state) {
  EstimatorParams params;
  params.median_window = static_cast<int>(state.range(0));
  params.fusion = "dual_ball";
  TactileOdometry odometry(params);
  const std::vector<SampleInputs> trace = MakeTrace();
  // the X13's counts for the same travel: k0 / k1 = (0.019 / 425) / (0.013 / 300)
  const double x13_per_x19 = (0.019 / 425.0) / (0.013 / 300.0);
  TrackballSample x19, x13;
  EstimatorOutput out;
  odometry.OnTrackballs(x19, x13, &out);  // the baseline sample at t_c
  odometry.StartContact(0);
  int64_t k = 0;
  double x13_x = 0.0, x13_z = 0.0;
  for (auto _ : state) {
    const SampleInputs& s = trace[k % kTraceSamples];
    ++k;
    const int64_t t_us = k * kSamplePeriodUs;
    odometry.OnJoints(JointsOf(s, t_us));
    odometry.OnEeAttitude(AttitudeOf(s, t_us));
    x19.t_us = x13.t_us = t_us;
    if (k % 4 >= 2) {  // traction on the X19 for half of every 4 samples
      x19.counts_x += s.m_x;
      x19.counts_z += s.m_z;
    }
    x13_x += x13_per_x19 * static_cast<double>(s.m_x);
    x13_z += x13_per_x19 * static_cast<double>(s.m_z);
    x13.counts_x = std::llround(x13_x);
    x13.counts_z = std::llround(x13_z);
    odometry.OnTrackballs(x19, x13, &out);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DualBallSample)->ArgName("median_window")->Arg(1)->Arg(3);

// one trackball sample with the 12 EE attitude samples (250 Hz) of its window, tilt-compensated:
// attitude_pairing held (0, paper) against window_mean (1)
void BM_AttitudePairingSample(benchmark::State& state) {
  EstimatorParams params;
  params.tilt_compensation = true;
  params.attitude_pairing = state.range(0) == 1 ? "window_mean" : "held";
  TactileOdometry odometry(params);
  const std::vector<SampleInputs> trace = MakeTrace();
  TrackballSample ball;
  EstimatorOutput out;
  odometry.OnTrackball(ball, &out);  // the baseline sample at t_c
  odometry.StartContact(0);
  int64_t k = 0;
  for (auto _ : state) {
    const SampleInputs& s = trace[k % kTraceSamples];
    ++k;
    const int64_t t_us = k * kSamplePeriodUs;
    for (int j = 1; j <= 12; ++j) {
      odometry.OnEeAttitude(AttitudeOf(s, t_us - kSamplePeriodUs + 4000 * j));
    }
    odometry.OnJoints(JointsOf(s, t_us));
    ball.t_us = t_us;
    ball.counts_x += s.m_x;
    ball.counts_z += s.m_z;
    odometry.OnTrackball(ball, &out);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AttitudePairingSample)->ArgName("window_mean")->Arg(0)->Arg(1);

// The tactile-inertial filter of mission.feedback: tactile, one body-IMU step (the
// 500 Hz prediction), and one step with the fixes that arrive on average with it (a wall fix
// every 25th step, a joint fix every 20th) cycled over 100 steps. Arg 0: prediction only.
void BM_TactileInertialStep(benchmark::State& state) {
  const bool with_fixes = state.range(0) != 0;
  TactileInertialFilter filter(TactileInertialParams{}, EeGeometry{});
  AttitudeSample attitude;
  filter.Start(WallFrameInW{}, InitialBodyState{}, attitude);
  ImuSample imu;
  imu.accel_mps2 = Eigen::Vector3d(0.01, -0.02, 9.81);
  JointSample joints;
  joints.d_m = -0.003;
  int64_t step = 0;
  for (auto _ : state) {
    ++step;
    imu.t_us = attitude.t_us = 2000 * step;
    filter.OnImu(imu, attitude);
    if (with_fixes && step % 25 == 0) {
      filter.OnWallFix(imu.t_us,
                       Eigen::Vector3d(1e-4 * static_cast<double>(step % 1000), 0.46, 0.0));
    }
    if (with_fixes && step % 20 == 0) {
      joints.t_us = imu.t_us;
      filter.OnJointsInContact(joints);
    }
    benchmark::DoNotOptimize(filter.estimate().p_WB);
  }
}
BENCHMARK(BM_TactileInertialStep)->ArgName("with_fixes")->Arg(0)->Arg(1);

}  // namespace
}  // namespace tacsim::estimator
