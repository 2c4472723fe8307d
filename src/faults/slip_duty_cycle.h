#pragma once
// Slip as intermittent traction loss (mujoco notes 5b). For the first share `severity` of every
// kSlipPeriodS of a slip window the ball's contact has no traction (sliding friction 0) and the
// ball is braked to rest (bearing damping kSlipBrakeNmspr): it stands still while the plate
// slides it over the wall (src/sim makes the contact frictionless, condim 1). For the rest of the
// period the contact is nominal and the ball rolls.
//
// Why this is physical: a trackball slips when the wall cannot drive it against its housing's
// drag, e.g. over dusty, wet or polished patches; there the ball loses traction and the housing
// stops it at once (I / c ~ 0.2 ms for the 19 mm ball). Rolling is lost for the time spent on such
// patches and regained within ~1.5 ms afterwards at 0.5 m/s (mu N r against I), so the share of
// rolling lost equals the share of time without traction whatever the speed, wall angle,
// direction or normal force (measured within 1 point: tests/faults/slip_grid_test.cc). A softer
// brake would let the ball coast for I / c and lose less; a stiffer one dumps the ball's spin
// into the plate in one step and lifts the other ball for a tick. The ball's friction on the
// vehicle really drops to 0 while it slides and the contact truth shows the slip velocity (= the
// plate's speed). A continuous brake with friction left on would be a seized ball instead: it drags
// the unsprung plate to its hinge limit (notes 5b). The period is long against the spin-up and
// short against the 20 Hz trackball window sums the estimator and the metrics use over a path.

#include <cstdint>

#include "core/time.h"

namespace tacsim::faults {

constexpr double kSlipPeriodS = 0.2;  ///< one traction-loss cycle
constexpr double kSlipBrakeNmspr =
    1e-3;  // stops a ball in ~0.2 ms   ///< bearing damping that holds a ball without traction

class SlipDutyCycle {
 public:
  SlipDutyCycle() = default;
  /// `severity` is clamped to [0, 1] and rounded to whole physics ticks of the period.
  SlipDutyCycle(double severity, int64_t physics_rate_hz);

  /// True while the ball has no traction, `ticks_into_window` ticks after the window opened.
  bool TractionLost(Tick ticks_into_window) const {
    return lost_ticks_ > 0 && ticks_into_window % period_ticks_ < lost_ticks_;
  }
  /// The share of each period without traction (after rounding to ticks).
  double severity() const { return static_cast<double>(lost_ticks_) / period_ticks_; }

 private:
  Tick period_ticks_ = 1;
  Tick lost_ticks_ = 0;
};

}  // namespace tacsim::faults
