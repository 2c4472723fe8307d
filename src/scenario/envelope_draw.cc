#include "scenario/envelope_draw.h"

#include <cmath>

#include "control/trajectory.h"
#include "core/rng.h"
#include "scenario/envelope.h"
#include "scenario/yaml_format.h"

namespace tacsim {
namespace {

constexpr uint64_t kEnvelopeStream = 0x656e76656c6f7065ULL;  // "envelope"

// three decimals: readable files, and still inside the range
double Round3(double value) { return std::round(value * 1000.0) / 1000.0; }

double Draw(RandomStream* rng, const Range& range) {
  return Round3(rng->Uniform(range.min, range.max));
}

double DrawLog(RandomStream* rng, const Range& range) {
  return Round3(std::exp(rng->Uniform(std::log(range.min), std::log(range.max))));
}

void DrawTrajectory(RandomStream* rng, const OperatingEnvelope& e, control::TrajectoryParams* t) {
  constexpr int kTypeCount = static_cast<int>(control::kTrajectoryTypes.size());
  const control::TrajectoryType type =
      control::kTrajectoryTypes[static_cast<int>(rng->Uniform(0.0, kTypeCount)) % kTypeCount].value;
  t->type = control::ToString(type);
  t->speed_mps = DrawLog(rng, e.speed_mps);
  // every size is drawn, so a draw's other values do not depend on its type
  const double line_length = Draw(rng, e.line_length_m);
  const double direction = rng->Uniform(0.0, 360.0);
  const double sine_length = Draw(rng, e.sine_length_m);
  const double amplitude = Draw(rng, e.sine_amplitude_m);
  const double wavelength = Draw(rng, e.sine_wavelength_m);
  const double radius = Draw(rng, e.circle_radius_m);
  const double rect_length = Draw(rng, e.rectangle_length_m);
  const double rect_height = Draw(rng, e.rectangle_height_m);
  if (type == control::TrajectoryType::kLine) {
    t->length_m = line_length;
    t->direction_deg = std::round(direction);
  } else if (type == control::TrajectoryType::kSine) {
    t->length_m = sine_length;
    t->amplitude_m = amplitude;
    t->wavelength_m = wavelength;
  } else if (type == control::TrajectoryType::kCircle) {
    t->radius_m = radius;
  } else {
    t->length_m = rect_length;
    t->height_m = rect_height;
  }
}

}  // namespace

const char* ToString(EnvelopeFault fault) {
  return fault == EnvelopeFault::kContactLoss ? "contact_loss" : "none";
}

Scenario DrawEnvelopeScenario(uint64_t seed, int index, EnvelopeFault fault) {
  const OperatingEnvelope& e = DeclaredEnvelope();
  RandomStream rng(seed * 0x9e3779b97f4a7c15ULL + static_cast<uint64_t>(index), kEnvelopeStream);
  Scenario s;
  s.name = std::string("envelope-") + ToString(fault) + "-" + std::to_string(seed) + "-" +
           std::to_string(index);
  s.seed = static_cast<int64_t>(seed * 1000 + static_cast<uint64_t>(index));
  s.trials = 1;
  // the take-off heading stays 180 deg (facing +y), the wall turns relative to it; its surface
  // passes 2 m ahead, the paper's set-up
  s.wall.yaw_deg = std::round(Draw(&rng, e.wall_yaw_rel_deg) * 10.0) / 10.0;
  s.randomize.initial_yaw_deg = e.initial_yaw_jitter_deg.max;
  s.wall.friction = std::round(Draw(&rng, e.friction) * 100.0) / 100.0;
  s.end_effector.spring_stiffness_npm = std::round(DrawLog(&rng, e.spring_npm));
  // a stiff spring presses at a smaller compression: the force stays inside the envelope
  const double d_limit_m = e.max_setpoint_force_n / s.end_effector.spring_stiffness_npm;
  s.mission.d_setpoint_m = -std::floor(std::min(0.003, d_limit_m) * 1e5) / 1e5;
  DrawTrajectory(&rng, e, &s.mission.trajectory);
  const double fault_u = rng.Uniform();
  const double duration_s = EstimateMissionDuration_s(s);
  s.duration_s = std::ceil(duration_s * 1.25 + 30.0);
  if (fault == EnvelopeFault::kContactLoss) {
    // a phase from just after the first contact to the end of the path, counted from t_c; the
    // estimate's alignment and path times set the span
    faults::FaultSpec push;
    push.type = "contact_loss";
    push.anchor = "contact";
    const double span_s = 0.5 + 0.5 * EstimateAlignment_s(s) + EstimatePath_s(s);
    push.start_s = std::round((0.5 + fault_u * span_s) * 10.0) / 10.0;
    push.end_s = push.start_s + 1.0;
    push.push_force_n = 6.0;
    s.faults.push_back(push);
    s.duration_s += 30.0;  // the re-approach
  }
  return s;
}

std::string EnvelopeScenarioYaml(const Scenario& s) {
  const control::TrajectoryParams& t = s.mission.trajectory;
  std::string y;
  y += "name: " + s.name + "\n";
  y += "seed: " + std::to_string(s.seed) + "\n";
  y += "duration_s: " + FormatDouble(s.duration_s) + "\n";
  y += "wall: {yaw_deg: " + FormatDouble(s.wall.yaw_deg) +
       ", friction: " + FormatDouble(s.wall.friction) + "}\n";
  y += "randomize: {initial_yaw_deg: " + FormatDouble(s.randomize.initial_yaw_deg) + "}\n";
  y += "end_effector: {spring_stiffness_npm: " + FormatDouble(s.end_effector.spring_stiffness_npm) +
       "}\n";
  y += "mission:\n";
  if (s.mission.d_setpoint_m != control::MissionParams{}.d_setpoint_m) {
    y += "  d_setpoint_m: " + FormatDouble(s.mission.d_setpoint_m) + "\n";
  }
  y += "  trajectory: {type: " + t.type + ", speed_mps: " + FormatDouble(t.speed_mps);
  switch (*control::ParseTrajectoryType(t.type)) {  // the envelope draws only valid types
    case control::TrajectoryType::kLine:
      y += ", length_m: " + FormatDouble(t.length_m) +
           ", direction_deg: " + FormatDouble(t.direction_deg);
      break;
    case control::TrajectoryType::kSine:
      y += ", length_m: " + FormatDouble(t.length_m) +
           ", amplitude_m: " + FormatDouble(t.amplitude_m) +
           ", wavelength_m: " + FormatDouble(t.wavelength_m);
      break;
    case control::TrajectoryType::kCircle:
      y += ", radius_m: " + FormatDouble(t.radius_m);
      break;
    case control::TrajectoryType::kRectangle:
      y += ", length_m: " + FormatDouble(t.length_m) + ", height_m: " + FormatDouble(t.height_m);
      break;
  }
  y += "}\n";
  if (!s.faults.empty()) {
    y += "faults:\n";
    for (const faults::FaultSpec& f : s.faults) {
      y += "  - {type: " + f.type + ", anchor: " + f.anchor +
           ", start_s: " + FormatDouble(f.start_s) + ", end_s: " + FormatDouble(f.end_s) +
           ", push_force_n: " + FormatDouble(f.push_force_n) + "}\n";
    }
  }
  return y;
}

}  // namespace tacsim
