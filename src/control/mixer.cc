#include "control/mixer.h"

#include <Eigen/LU>
#include <algorithm>

namespace tacsim::control {

Mixer::Mixer(const std::array<Rotor, 4>& rotors, double torque_coeff_m, double max_thrust_n)
    : max_thrust_n_(max_thrust_n) {
  for (int i = 0; i < 4; ++i) {
    // force f along z_B at (x, y): torque (y f, -x f, 0); drag torque yaw_sign * c * f about z_B
    allocation_(0, i) = 1.0;
    allocation_(1, i) = rotors[i].y_m;
    allocation_(2, i) = -rotors[i].x_m;
    allocation_(3, i) = rotors[i].yaw_sign * torque_coeff_m;
  }
  allocation_inverse_ = allocation_.inverse();
}

Eigen::Vector4d Mixer::Wrench(const RotorCommand& command) const {
  const Eigen::Vector4d f(command.thrust_n[0], command.thrust_n[1], command.thrust_n[2],
                          command.thrust_n[3]);
  return allocation_ * f;
}

RotorCommand Mixer::Mix(double thrust_n, const Eigen::Vector3d& torque_B) const {
  const Eigen::Vector4d f_thrust = allocation_inverse_.col(0) * thrust_n;
  const Eigen::Vector4d f_roll_pitch =
      allocation_inverse_.col(1) * torque_B.x() + allocation_inverse_.col(2) * torque_B.y();
  const Eigen::Vector4d f_yaw = allocation_inverse_.col(3) * torque_B.z();

  // roll and pitch: scale down only if they cannot fit in [0, max] at any collective
  const double rp_span = f_roll_pitch.maxCoeff() - f_roll_pitch.minCoeff();
  const double rp_scale = rp_span > max_thrust_n_ ? max_thrust_n_ / rp_span : 1.0;
  Eigen::Vector4d f = f_thrust + rp_scale * f_roll_pitch;
  // then shift the collective to fit (keeps attitude control at the cost of thrust)
  const double overshoot_high = f.maxCoeff() - max_thrust_n_;
  const double overshoot_low = -f.minCoeff();
  if (overshoot_high > 0) f.array() -= overshoot_high;
  if (overshoot_low > 0) f.array() += overshoot_low;

  // yaw gets what headroom is left
  double yaw_scale = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (f_yaw[i] > 1e-12) yaw_scale = std::min(yaw_scale, (max_thrust_n_ - f[i]) / f_yaw[i]);
    if (f_yaw[i] < -1e-12) yaw_scale = std::min(yaw_scale, (0.0 - f[i]) / f_yaw[i]);
  }
  yaw_scale = std::max(0.0, yaw_scale);
  f += yaw_scale * f_yaw;

  RotorCommand command;
  for (int i = 0; i < 4; ++i) command.thrust_n[i] = std::clamp(f[i], 0.0, max_thrust_n_);
  return command;
}

}  // namespace tacsim::control
