// Runs the installed tactile odometry on a synthetic trackball sequence and checks it against
// the closed-form answer of paper eqs 2-4: a constant heading phi and constant count increments
// give p_SO = k Ry(phi) (sum m_x, 0, sum m_z) with k = pi D / N. Also mixes a hover wrench with
// tacsim::control and checks that the rotor thrusts give it back. Exit 0 when both hold.
#include <cmath>
#include <cstdio>

#include "control/mixer.h"
#include "core/airframe.h"
#include "estimator/tactile_odometry.h"

namespace {

int failures = 0;

void ExpectNear(const char* what, double got, double want, double tolerance) {
  if (std::abs(got - want) > tolerance) {
    std::printf("FAIL %s: got %.12g, want %.12g (tolerance %g)\n", what, got, want, tolerance);
    ++failures;
  }
}

}  // namespace

int main() {
  using tacsim::estimator::TactileOdometry;
  tacsim::estimator::EstimatorParams params;  // 19 mm ball, 425 counts/rev, no median
  TactileOdometry odometry(params);

  const double phi_rad = 30.0 * 3.14159265358979323846 / 180.0;
  tacsim::JointSample joints;
  tacsim::AttitudeSample attitude;
  attitude.phi_rad = phi_rad;
  odometry.OnJoints(joints);
  odometry.OnEeAttitude(attitude);
  odometry.StartContact(0);

  // 20 Hz samples: the first is the baseline, then 7 counts along x and -3 along z per sample
  const int samples = 101;
  const int64_t step_x = 7, step_z = -3;
  tacsim::estimator::EstimatorOutput out;
  for (int i = 0; i < samples; ++i) {
    tacsim::TrackballSample sample;
    sample.t_us = 50000 * (i + 1);
    sample.counts_x = step_x * i;
    sample.counts_z = step_z * i;
    odometry.OnTrackball(sample, &out);
  }

  const double k = 3.14159265358979323846 * 0.019 / 425.0;
  const double mx = k * step_x * (samples - 1), mz = k * step_z * (samples - 1);
  const double c = std::cos(phi_rad), s = std::sin(phi_rad);
  if (!out.valid) {
    std::printf("FAIL the last output is not valid\n");
    ++failures;
  }
  ExpectNear("k_m_per_count", odometry.k_m_per_count(), k, 1e-15);
  ExpectNear("p_SO.x", out.p_SO.x(), c * mx + s * mz, 1e-12);
  ExpectNear("p_SO.y", out.p_SO.y(), 0.0, 1e-12);
  ExpectNear("p_SO.z", out.p_SO.z(), -s * mx + c * mz, 1e-12);
  ExpectNear("path_length_m", out.path_length_m, std::hypot(mx, mz), 1e-12);

  // tacsim::control: a hover wrench within the rotor limits comes back unchanged
  const tacsim::control::Mixer mixer(tacsim::XRotorLayout(0.174), 0.016, 8.5);
  const Eigen::Vector3d torque_B(0.1, -0.05, 0.01);
  const Eigen::Vector4d wrench = mixer.Wrench(mixer.Mix(19.6, torque_B));
  ExpectNear("mixer thrust", wrench[0], 19.6, 1e-9);
  ExpectNear("mixer torque x", wrench[1], torque_B.x(), 1e-9);

  std::printf("odometry_consumer: p_SO = (%.6f, %.6f, %.6f) m after %d samples: %s\n", out.p_SO.x(),
              out.p_SO.y(), out.p_SO.z(), samples, failures == 0 ? "ok" : "FAILED");
  return failures == 0 ? 0 : 1;
}
