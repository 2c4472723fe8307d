#pragma once
// Desired TCP paths in the wall frame S (paper eq 14): x = wall left seen from the UAV, y = wall
// normal (always 0 on the path), z = up. Every path starts at the origin of S (the contact point)
// at t = 0 and holds its end point once finished.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "control/mission_params.h"
#include "core/named_values.h"

namespace tacsim::control {

// TrajectoryType and its names, kTrajectoryTypes: control/mission_params.yaml

/// A name of kTrajectoryTypes; nullopt for anything else.
std::optional<TrajectoryType> ParseTrajectoryType(const std::string& name);
const char* ToString(TrajectoryType type);

/// One point of a path.
struct TrajectorySample {
  Eigen::Vector3d p_SO_m = Eigen::Vector3d::Zero();    ///< TCP position in S [m], y = 0
  Eigen::Vector3d v_SO_mps = Eigen::Vector3d::Zero();  ///< TCP velocity in S [m/s], 0 once done
  bool finished = false;                               ///< t >= duration
};

/// A path of TrajectoryParams, evaluated in closed form (no state, no allocation):
/// - line: p = s (cos a, 0, sin a), s = v t up to length_m, a = direction_deg.
/// - sine: x = v t up to length_m, z = amplitude sin(2 pi x / wavelength); constant lateral
///   speed v (the paper's "same lateral velocity"), so the path speed exceeds v on the slopes.
/// - circle: p = r (sin a, 0, cos a - 1), a = v t / r: starts at the top of the circle (the
///   contact point), first toward +x_S and down, one turn at constant speed v.
/// - rectangle: length_m along +x_S, height_m down (-z_S), back along -x_S, up to the start
///   (the authors' corner order 1-2-3-4), at constant speed v.
class WallTrajectory {
 public:
  /// Throws std::invalid_argument with CheckTrajectoryParams' message when params are invalid.
  explicit WallTrajectory(const TrajectoryParams& params);

  TrajectoryType type() const { return type_; }
  /// Time from the start to the end of the path [s].
  double duration_s() const { return duration_s_; }
  /// Length of the path [m] (sine: numerically integrated).
  double path_length_m() const { return path_length_m_; }

  /// The path at time t_s from its start; t < 0 gives the origin at rest, t >= duration the end
  /// point at rest.
  TrajectorySample Sample(double t_s) const;
  Eigen::Vector3d Position(double t_s) const { return Sample(t_s).p_SO_m; }
  Eigen::Vector3d Velocity(double t_s) const { return Sample(t_s).v_SO_mps; }
  bool Finished(double t_s) const { return t_s >= duration_s_; }

 private:
  TrajectoryType type_ = TrajectoryType::kLine;
  double speed_mps_ = 0.0;
  double length_m_ = 0.0;
  double direction_rad_ = 0.0;
  double amplitude_m_ = 0.0;
  double wavelength_m_ = 1.0;
  double radius_m_ = 0.0;
  double height_m_ = 0.0;
  double duration_s_ = 0.0;
  double path_length_m_ = 0.0;
};

}  // namespace tacsim::control
