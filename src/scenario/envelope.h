#pragma once
// The declared operating envelope (docs/results/envelope.md): the ranges of the world and the
// mission inside which the wall follower is measured to complete (scripts/soak, ctest -L soak).
// A scenario outside it still runs; EnvelopeWarnings names each key and the limit it leaves.
// EstimateMissionDuration_s tells how long a nominal mission of a scenario takes, so a
// duration_s too short for its mission is caught before the run.

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace tacsim {

struct Range {
  double min = 0.0;
  double max = 0.0;
  bool Contains(double value) const { return value >= min && value <= max; }
};

/// The envelope's limits. Sizes are the path's own keys, per trajectory type.
struct OperatingEnvelope {
  /// wall.yaw_deg relative to the approach heading; beyond ~33 deg a rotor disk reaches the wall
  /// before the balls can hold it off (docs/results/envelope.md)
  Range wall_yaw_rel_deg{-25.0, 25.0};
  Range initial_yaw_jitter_deg{0.0, 20.0};  ///< randomize.initial_yaw_deg on top of it
  Range speed_mps{0.03, 0.5};               ///< mission.trajectory.speed_mps
  Range friction{0.2, 1.5};                 ///< wall.friction (below: the slip regime)
  Range spring_npm{200.0, 1200.0};          ///< end_effector.spring_stiffness_npm
  /// the pressing force k |mission.d_setpoint_m| [N]: more leaves the mixer no yaw headroom
  /// (the vehicle tilts ~13 deg to push 4.5 N and its yaw runs away on the wall)
  double max_setpoint_force_n = 3.0;
  Range line_length_m{0.2, 1.5};
  Range sine_length_m{0.5, 1.5};
  Range sine_amplitude_m{0.05, 0.25};
  Range sine_wavelength_m{0.5, 1.5};
  Range circle_radius_m{0.1, 0.4};
  Range rectangle_length_m{0.2, 1.0};
  Range rectangle_height_m{0.2, 0.6};
};

const OperatingEnvelope& DeclaredEnvelope();

/// Wall yaw relative to the take-off heading [deg], wrapped to [-180, 180): wall.yaw_deg minus
/// (vehicle.start_yaw_deg - 180), the heading that faces a wall at yaw 0.
double WallYawRelativeToTakeoff_deg(const Scenario& scenario);

/// One line per key outside the envelope: "KEY = VALUE is outside the operating envelope
/// [MIN, MAX] ...". Empty inside it.
std::vector<std::string> EnvelopeWarnings(const Scenario& scenario);

/// The alignment time [s] of the 2-point law at its rate for the largest expected misalignment
/// (wall yaw relative to the take-off heading, the wall jitter, and the take-off heading jitter
/// when mission.approach_heading is takeoff), down to the gate; 0 without alignment.
double EstimateAlignment_s(const Scenario& scenario);

/// The path's duration [s]; 0 for an invalid path (the validation reports it).
double EstimatePath_s(const Scenario& scenario);

/// The time [s] a nominal mission of `scenario` needs from take-off to touch-down: take-off and
/// hover, the approach ramp, the contact hold, the alignment at the yaw law's rate for the
/// largest expected misalignment (wall yaw relative to the take-off heading plus both jitters),
/// the path, its end hold, the departure and the landing, without contact losses.
double EstimateMissionDuration_s(const Scenario& scenario);

/// "duration_s = D is shorter than the mission's estimated N s ..." when duration_s is below
/// EstimateMissionDuration_s; empty otherwise.
std::string DurationWarning(const Scenario& scenario);

}  // namespace tacsim
