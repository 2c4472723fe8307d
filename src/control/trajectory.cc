#include "control/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/mission_rules.h"
#include "core/rotation.h"

namespace tacsim::control {
namespace {

// rectangle corners in order, as arc length along the perimeter
TrajectorySample RectangleAt(double s, double length, double height, double speed) {
  TrajectorySample out;
  if (s < length) {
    out.p_SO_m = {s, 0.0, 0.0};
    out.v_SO_mps = {speed, 0.0, 0.0};
  } else if (s < length + height) {
    out.p_SO_m = {length, 0.0, -(s - length)};
    out.v_SO_mps = {0.0, 0.0, -speed};
  } else if (s < 2.0 * length + height) {
    out.p_SO_m = {length - (s - length - height), 0.0, -height};
    out.v_SO_mps = {-speed, 0.0, 0.0};
  } else {
    out.p_SO_m = {0.0, 0.0, -height + (s - 2.0 * length - height)};
    out.v_SO_mps = {0.0, 0.0, speed};
  }
  return out;
}

// arc length of z = a sin(2 pi x / w) over [0, length] (Simpson, 2000 panels)
double SineArcLength(double amplitude, double wavelength, double length) {
  constexpr int kPanels = 2000;
  const double h = length / kPanels;
  const double kx = 2.0 * kPi / wavelength;
  auto speed = [&](double x) {
    const double slope = amplitude * kx * std::cos(kx * x);
    return std::sqrt(1.0 + slope * slope);
  };
  double sum = speed(0.0) + speed(length);
  for (int i = 1; i < kPanels; ++i) sum += (i % 2 ? 4.0 : 2.0) * speed(i * h);
  return sum * h / 3.0;
}

}  // namespace

std::optional<TrajectoryType> ParseTrajectoryType(const std::string& name) {
  return ValueOf(kTrajectoryTypes, name);
}

const char* ToString(TrajectoryType type) { return NameOf(kTrajectoryTypes, type); }

WallTrajectory::WallTrajectory(const TrajectoryParams& params) {
  const std::string error = CheckTrajectoryParams(params);
  if (!error.empty()) throw std::invalid_argument(error);
  type_ = *ParseTrajectoryType(params.type);
  speed_mps_ = params.speed_mps;
  length_m_ = params.length_m;
  direction_rad_ = params.direction_deg * kDegToRad;
  amplitude_m_ = params.amplitude_m;
  wavelength_m_ = params.wavelength_m;
  radius_m_ = params.radius_m;
  height_m_ = params.height_m;
  switch (type_) {
    case TrajectoryType::kLine:
      path_length_m_ = length_m_;
      duration_s_ = length_m_ / speed_mps_;
      break;
    case TrajectoryType::kSine:
      // lateral speed is v, so the duration follows from the extent along x
      path_length_m_ = SineArcLength(amplitude_m_, wavelength_m_, length_m_);
      duration_s_ = length_m_ / speed_mps_;
      break;
    case TrajectoryType::kCircle:
      path_length_m_ = 2.0 * kPi * radius_m_;
      duration_s_ = path_length_m_ / speed_mps_;
      break;
    case TrajectoryType::kRectangle:
      path_length_m_ = 2.0 * (length_m_ + height_m_);
      duration_s_ = path_length_m_ / speed_mps_;
      break;
  }
}

TrajectorySample WallTrajectory::Sample(double t_s) const {
  TrajectorySample out;
  if (!(t_s >= 0.0)) return out;  // origin at rest before the start (also for NaN)
  out.finished = t_s >= duration_s_;
  const double t = std::min(t_s, duration_s_);
  // speed is zeroed after the end so the feed-forward stops with the path
  const double v = out.finished ? 0.0 : speed_mps_;
  switch (type_) {
    case TrajectoryType::kLine: {
      const Eigen::Vector3d direction(std::cos(direction_rad_), 0.0, std::sin(direction_rad_));
      out.p_SO_m = (speed_mps_ * t) * direction;
      out.v_SO_mps = v * direction;
      break;
    }
    case TrajectoryType::kSine: {
      const double kx = 2.0 * kPi / wavelength_m_;
      const double x = speed_mps_ * t;
      out.p_SO_m = {x, 0.0, amplitude_m_ * std::sin(kx * x)};
      out.v_SO_mps = {v, 0.0, amplitude_m_ * kx * std::cos(kx * x) * v};
      break;
    }
    case TrajectoryType::kCircle: {
      const double a = speed_mps_ * t / radius_m_;
      out.p_SO_m = {radius_m_ * std::sin(a), 0.0, radius_m_ * (std::cos(a) - 1.0)};
      out.v_SO_mps = {v * std::cos(a), 0.0, -v * std::sin(a)};
      break;
    }
    case TrajectoryType::kRectangle: {
      out = RectangleAt(speed_mps_ * t, length_m_, height_m_, v);
      out.finished = t_s >= duration_s_;
      break;
    }
  }
  if (out.finished) {
    // exact end point: the closed paths return to the origin
    if (type_ == TrajectoryType::kCircle || type_ == TrajectoryType::kRectangle) {
      out.p_SO_m.setZero();
    }
    out.v_SO_mps.setZero();
  }
  return out;
}

}  // namespace tacsim::control
