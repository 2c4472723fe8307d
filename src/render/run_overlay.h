#pragma once
// What the overlays show, gathered from a running Simulation every tick: the true TCP path while
// the sensing ball touches the wall, the estimated TCP path while the mission holds contact and
// the odometry is valid, the contact force at the sensing ball and the numbers of the text
// panel. No GL.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "control/mission_types.h"
#include "sim/simulation.h"

namespace tacsim::render {

/// One point of a drawn path; `starts_segment` breaks the line (contact lost, estimate invalid).
struct PathPoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  bool starts_segment = true;
};

/// A polyline sampled at a minimum spacing, with a fixed capacity (no allocation after
/// construction; points beyond the capacity are dropped).
class PathTrace {
 public:
  PathTrace(size_t capacity, double spacing_m);
  /// Adds `p_W` while `active`; an inactive call ends the current segment.
  void Add(const Eigen::Vector3d& p_W, bool active);
  const std::vector<PathPoint>& points() const { return points_; }
  size_t dropped() const { return dropped_; }

 private:
  std::vector<PathPoint> points_;
  size_t capacity_;
  double spacing_m_;
  bool segment_open_ = false;
  size_t dropped_ = 0;
};

/// The numbers of the text panel.
struct OverlayStatus {
  double t_s = 0.0;
  control::MissionState state = control::MissionState::kIdle;
  double d_m = 0.0;             ///< linear joint, <= 0 in compression
  double theta_rad = 0.0;       ///< revolute joint
  double normal_force_n = 0.0;  ///< sensing-ball normal force
  bool ball_contact = false;
  bool odometry_valid = false;
  double odometry_error_m = 0.0;  ///< |p_SO_est - p_SO_true| while valid (mission in contact)
};

/// The contact-force arrow: at the sensing ball's contact point, along the wall normal.
struct ContactArrow {
  bool active = false;
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< force on the ball from the wall [N]
};

class RunOverlay {
 public:
  /// `capacity` points per path, sampled every `spacing_m`.
  explicit RunOverlay(size_t capacity = 20000, double spacing_m = 0.002);

  /// Reads the tick that `simulation` has just run (call after every Step).
  void OnTick(const sim::Simulation& simulation);

  const PathTrace& true_path() const { return true_path_; }
  const PathTrace& estimated_path() const { return estimated_path_; }
  const OverlayStatus& status() const { return status_; }
  const ContactArrow& arrow() const { return arrow_; }
  /// The true wall's outward normal in W.
  const Eigen::Vector3d& wall_normal_W() const { return wall_normal_W_; }

 private:
  PathTrace true_path_;
  PathTrace estimated_path_;
  OverlayStatus status_;
  ContactArrow arrow_;
  Eigen::Vector3d wall_normal_W_ = Eigen::Vector3d::UnitY();
  bool have_p_WO_contact_ = false;
  Eigen::Vector3d p_WO_contact_ = Eigen::Vector3d::Zero();  ///< true TCP at the mission's t_c
};

/// The panel as two newline-separated columns (titles, values) for mjr_overlay.
void FormatStatus(const OverlayStatus& status, std::string* titles, std::string* values);

}  // namespace tacsim::render
