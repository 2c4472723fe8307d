#pragma once
// Rotor layout of the X quadrotor, shared by the physics model (src/sim) and the mixer
// (src/control) so the two can never disagree about which rotor is where and which way it spins.

#include <array>

namespace tacsim {

struct Rotor {
  double x_m = 0.0;       ///< position in B (x left)
  double y_m = 0.0;       ///< position in B (y back)
  double yaw_sign = 1.0;  ///< +1: its drag torque on the body is about +z_B
};

/// Four rotors at (+-arm, +-arm) in B; diagonal pairs spin the same way.
inline std::array<Rotor, 4> XRotorLayout(double arm_m) {
  return {{{+arm_m, +arm_m, -1.0},
           {-arm_m, -arm_m, -1.0},
           {+arm_m, -arm_m, +1.0},
           {-arm_m, +arm_m, +1.0}}};
}

}  // namespace tacsim
