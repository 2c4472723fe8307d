// Integration: the onboard software flies whole missions in MuJoCo: the paper's sets
// complete in contact, alignment converges from large initial angles, the distance PID holds the
// compression, every trajectory type is tracked, and the odometry follows the true TCP path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/rotation.h"
#include "metrics/run_metrics.h"
#include "scenario/scenario_io.h"
#include "sensors/so3.h"
#include "sim/simulation.h"

namespace tacsim::sim {
namespace {

using control::MissionState;

// one record per planner tick
struct Sample {
  MissionState state;
  double t_s;
  double d_m;
  double theta_rad;
  bool ball_contact;
  Eigen::Vector3d p_SO_true;  // TCP in the TRUE wall frame, origin at the TCP at t_c (eq 17)
  Eigen::Vector3d p_SO_est;
  Eigen::Vector3d p_SO_des;
  Eigen::Vector3d p_SO_track;  // TCP in the mission's ESTIMATED wall frame (what it tracks)
  bool estimate_valid;
  // since t_c: the wall-plane travel that the tilt-compensated eqs 3-4 read into the odometry
  // from the sensing ball's spin about the wall normal relative to the plate (SpinLeak)
  Eigen::Vector3d spin_leak_S;
};

// The tilt-compensated projection (estimator.tilt_compensation) solves the ball's rotation in
// the wall plane assuming it has no component about the wall normal y_S. A relative spin
// w_S = (0, s, 0) still reaches the sensor of a pitched plate: w_P = R_PS w_S, read as
// r (-w_P.z, w_P.x). Returns the wall travel the solve makes of that reading; for a plate
// pitched by alpha (heading 0) it is (r s tan(alpha), 0, 0), by hand.
Eigen::Vector3d SpinLeak(const Eigen::Matrix3d& R_SP, double spin_rad, double radius_m) {
  const Eigen::Matrix3d R_PS = R_SP.transpose();
  const Eigen::Vector3d w_P = R_PS.col(1) * spin_rad;
  // (w_P.x, w_P.z) = M (a, b) for a rotation (a, 0, b) in S: invert M
  const double m00 = R_PS(0, 0), m01 = R_PS(0, 2), m10 = R_PS(2, 0), m11 = R_PS(2, 2);
  const double det = m00 * m11 - m01 * m10;
  const double a = (m11 * w_P.x() - m01 * w_P.z()) / det;
  const double b = (m00 * w_P.z() - m10 * w_P.x()) / det;
  return radius_m * Eigen::Vector3d(-b, 0.0, a);
}

struct Flight {
  RunResult result;
  std::vector<Sample> samples;
  bool reached(MissionState state) const {
    for (const Sample& s : samples) {
      if (s.state == state) return true;
    }
    return false;
  }
};

Flight Fly(const Scenario& scenario) {
  Simulation simulation(scenario);
  Flight flight;
  const Eigen::Matrix3d R_WS_true = Rz(kPi + simulation.scenario().wall.yaw_deg * kDegToRad);
  Eigen::Vector3d p_WO_c = Eigen::Vector3d::Zero();
  bool have_contact = false;
  const int planner_period = static_cast<int>(scenario.physics.rate_hz / 20);
  const double radius_m = 0.5 * simulation.scenario().sensors.trackball.ball_diameter_m;
  Eigen::Vector3d spin_leak_S = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_PBall_prev = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_WP_prev = Eigen::Quaterniond::Identity();
  while (simulation.Step()) {
    const Truth& truth = simulation.plant().truth();
    if (have_contact) {
      // the ball's rotation relative to the plate over the tick, as the sensor model forms it
      const Eigen::Vector3d dtheta_P =
          sensors::RotationVector(truth.ball[0].q_PBall * q_PBall_prev.conjugate());
      const Eigen::Matrix3d R_SP = R_WS_true.transpose() * q_WP_prev.toRotationMatrix();
      spin_leak_S += SpinLeak(R_SP, (R_SP * dtheta_P).y(), radius_m);
    }
    q_PBall_prev = truth.ball[0].q_PBall;
    q_WP_prev = truth.q_WP;
    if ((simulation.tick() - 1) % planner_period != 0) continue;
    const control::MissionOutput& out = simulation.mission_output();
    if (out.t_contact_us >= 0 && !have_contact) {
      p_WO_c = truth.p_WO;
      have_contact = true;
    }
    if (!have_contact) continue;
    Sample s;
    s.state = out.state;
    s.t_s = 1e-6 * truth.t_us;
    s.d_m = truth.d_m;
    s.theta_rad = truth.theta_rad;
    s.ball_contact = truth.ball[0].in_contact;
    s.p_SO_true = R_WS_true.transpose() * (truth.p_WO - p_WO_c);
    s.p_SO_est = simulation.estimate().p_SO;
    s.estimate_valid = simulation.estimate().valid;
    s.p_SO_des = out.p_SO_des;
    s.p_SO_track = out.R_WS.transpose() * (truth.p_WO - out.p_WO_c);
    s.spin_leak_S = spin_leak_S;
    flight.samples.push_back(s);
  }
  flight.result = simulation.Finish();
  return flight;
}

// a paper set as flown nominally: its wall, path and mission options, but noise-free default
// sensors, no faults and the revolute joint resting at 0 (the paper's error mechanisms off)
// noise-free default sensors, no faults and the revolute joint resting at 0 (the paper's error
// mechanisms off)
Scenario NoiseFree(Scenario scenario) {
  scenario.faults.clear();
  scenario.sensors = sensors::SensorParams();
  scenario.randomize.hinge_rest_deg = 0.0;
  return scenario;
}

Scenario LoadPaperSet(const std::string& name) {
  return NoiseFree(
      LoadScenarioFile(std::string(TACSIM_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml"));
}

// the closed-loop odometry bound with noise-free sensors: 3 mm per metre of path (at least one
// metre) + 1 mm (why not 1 mm/m: MissionCompletesInContactAndOdometryFollowsTheTcp)
double OdometryBoundM(double true_length_m) { return 0.003 * std::max(1.0, true_length_m) + 0.001; }

std::vector<Sample> InState(const Flight& flight, MissionState state) {
  std::vector<Sample> out;
  for (const Sample& s : flight.samples) {
    if (s.state == state) out.push_back(s);
  }
  return out;
}

class PaperSet : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperSet, MissionCompletesInContactAndOdometryFollowsTheTcp) {
  const Flight flight = Fly(LoadPaperSet(GetParam()));
  ASSERT_TRUE(flight.result.ok) << GetParam() << ": " << flight.result.failure;
  EXPECT_TRUE(flight.result.mission_complete) << GetParam() << ": mission reached DONE";
  const std::vector<Sample> follow = InState(flight, MissionState::kFollow);
  ASSERT_GT(follow.size(), 100u) << GetParam() << ": planner ticks in FOLLOW";
  int in_contact = 0;
  double true_length_m = 0.0;
  for (size_t i = 0; i < follow.size(); ++i) {
    in_contact += follow[i].ball_contact ? 1 : 0;
    if (i > 0) true_length_m += (follow[i].p_SO_true - follow[i - 1].p_SO_true).norm();
  }
  EXPECT_GE(100.0 * in_contact / follow.size(), 95.0)
      << GetParam() << ": share of the path with the sensing ball in contact [%]";
  // the paper's coverage metric (functional odometry) over the contact phase, t_c to path end
  metrics::PhaseTimes phase;
  phase.t_contact_us = flight.result.t_contact_us;
  phase.t_aligned_us = flight.result.t_aligned_us;
  for (const RunEvent& event : flight.result.events) {
    if (event.type == "trajectory_finished") {
      phase.t_end_us = event.t_us;
      break;
    }
  }
  const metrics::RunMetrics scores =
      metrics::ComputeRunMetrics(flight.result.log, phase, EeGeometry());
  EXPECT_GE(scores.coverage_pct, 95.0) << GetParam() << ": coverage [%] without faults";
  // no faults, noise-free sensors: the odometry stays within 3 mm per metre (+1 mm) of the true
  // TCP path. Not 1 mm/m: pushing tilts the vehicle and the rigidly mounted plate by ~3 deg, so
  // the ball's rolling axis is ~3 deg off the sensor axes (cos 3 deg = 0.14 % short, mujoco
  // notes P12), a physical effect that eq 4 does not model and the paper's k calibration absorbs.
  // The estimator alone meets 1 mm/m on ideal inputs (estimator_unit_tests OdometryPathTest).
  const Sample& last = follow.back();
  const double error_m = (last.p_SO_est - last.p_SO_true).norm();
  EXPECT_LT(error_m, OdometryBoundM(true_length_m))
      << GetParam() << ": TCP odometry error at the end of the path [m] after " << true_length_m
      << " m";
}

// the end-of-path odometry of a flight: the TCP error, its true path length and the spin leak
struct EndOfPath {
  Eigen::Vector3d error_S = Eigen::Vector3d::Zero();  // p_SO_est - p_SO_true
  Eigen::Vector3d spin_leak_S = Eigen::Vector3d::Zero();
  double true_length_m = 0.0;
  double error_per_m() const { return error_S.norm() / true_length_m; }
  // what remains once the spin about the wall normal is taken out
  double unexplained_per_m() const { return (error_S - spin_leak_S).norm() / true_length_m; }
};

EndOfPath FlyToTheEnd(const Scenario& scenario, const std::string& what) {
  const Flight flight = Fly(scenario);
  EndOfPath end;
  EXPECT_TRUE(flight.result.ok) << what << ": " << flight.result.failure;
  const std::vector<Sample> follow = InState(flight, MissionState::kFollow);
  EXPECT_GT(follow.size(), 100u) << what << ": planner ticks in FOLLOW";
  if (follow.size() < 2) return end;
  for (size_t i = 1; i < follow.size(); ++i) {
    end.true_length_m += (follow[i].p_SO_true - follow[i - 1].p_SO_true).norm();
  }
  end.error_S = follow.back().p_SO_est - follow.back().p_SO_true;
  end.spin_leak_S = follow.back().spin_leak_S;
  return end;
}

// estimator.tilt_compensation projects the ball travel onto the wall plane with the EE
// IMU's roll and pitch, and estimator.attitude_pairing: window_mean pairs each increment with the
// attitude over its window (the vehicle rolls about the wall normal in step with the 20 Hz
// planner, so the held end-of-window heading drifts the path vertically). Measured, end-of-path
// TCP error per metre (paper / compensated, held / compensated, window_mean): set 1 2.07 / 1.68 /
// 1.44, set 2 1.89 / 0.98 / 0.55, set 3 1.77 / 1.40 / 1.20, set 4 1.84 / 0.83 / 0.40, set 5 3.48 /
// 0.75 / 0.51 mm/m. What stays on sets 1 and 3 lies along the path and is the spin leak: the
// ball spins about the wall normal relative to the plate (MuJoCo's ball-joint frictionloss acts
// per ball-fixed axis and drags the spin; 1.8 rad over set 1's metre), and the pitched plate's
// sensor reads r tan(pitch) of it as travel, which two sensor axes cannot tell from rolling. With
// the leak taken out (from the simulation's ball rotation) every set is within 1 mm/m.
TEST_P(PaperSet, TiltCompensationKeepsTheOdometryWithinOneMillimetrePerMetre) {
  Scenario paper = LoadPaperSet(GetParam());
  paper.end_effector.ball_bearing_model = "per_dof";  // the model whose spin leak this measures
  Scenario held = paper;
  held.estimator.tilt_compensation = true;
  Scenario windowed = held;
  windowed.estimator.attitude_pairing = "window_mean";
  const EndOfPath e_paper = FlyToTheEnd(paper, GetParam() + " paper");
  const EndOfPath e_held = FlyToTheEnd(held, GetParam() + " tilt_compensation");
  const EndOfPath e_windowed = FlyToTheEnd(windowed, GetParam() + " window_mean");
  if (HasFailure()) return;
  std::printf(
      "%s: noise-free odometry error per metre: paper %.2f, tilt_compensation %.2f, + "
      "window_mean %.2f mm/m; spin leak (%.2f, %.2f) mm, error without it %.2f mm/m\n",
      GetParam().c_str(), 1e3 * e_paper.error_per_m(), 1e3 * e_held.error_per_m(),
      1e3 * e_windowed.error_per_m(), 1e3 * e_windowed.spin_leak_S.x(),
      1e3 * e_windowed.spin_leak_S.z(), 1e3 * e_windowed.unexplained_per_m());
  EXPECT_LT(e_held.error_per_m(), e_paper.error_per_m())
      << GetParam() << ": TCP error per metre, tilt_compensation against the paper's eq 4";
  EXPECT_LT(e_windowed.error_per_m(), e_held.error_per_m())
      << GetParam() << ": TCP error per metre, attitude_pairing window_mean against held";
  // the remainder is the spin leak: along the path it agrees to 0.2 mm (measured <= 0.08 mm)
  EXPECT_NEAR(e_windowed.error_S.x(), e_windowed.spin_leak_S.x(), 2e-4)
      << GetParam() << ": along-path TCP error [m] against the spin leak r tan(pitch) s";
  EXPECT_LT(e_windowed.unexplained_per_m(), 0.001)
      << GetParam() << ": TCP error per metre without the spin leak, window_mean";
  // regression band on the raw error (measured at most 1.44 mm/m, set 1)
  EXPECT_LT(e_windowed.error_per_m(), 0.0016)
      << GetParam() << ": TCP error per metre, tilt_compensation + window_mean";
}

// The same flights with an isotropic bearing (end_effector.ball_bearing_friction_nm: 0, only the
// viscous damping, which pulls the relative rotation's wall-normal part to zero): no spin leak,
// and the improved estimator meets 1 mm/m on every set (measured 0.04-0.36 mm/m).
TEST_P(PaperSet, IsotropicBearingLeavesNoSpinAndMeetsOneMillimetrePerMetre) {
  Scenario scenario = LoadPaperSet(GetParam());
  scenario.end_effector.ball_bearing_friction_nm = 0.0;
  scenario.estimator.tilt_compensation = true;
  scenario.estimator.attitude_pairing = "window_mean";
  const EndOfPath end = FlyToTheEnd(scenario, GetParam() + " isotropic bearing");
  if (HasFailure()) return;
  std::printf("%s, isotropic bearing: %.2f mm/m, spin leak %.3f mm\n", GetParam().c_str(),
              1e3 * end.error_per_m(), 1e3 * end.spin_leak_S.norm());
  EXPECT_LT(end.spin_leak_S.norm(), 1e-4)
      << GetParam() << ": spin leak [m] with a frictionless (isotropic, viscous) bearing";
  EXPECT_LT(end.error_per_m(), 0.001)
      << GetParam() << ": TCP error per metre, isotropic bearing, tilt_compensation + window_mean";
}

// The default bearing friction (1e-4 N m) with end_effector.ball_bearing_model: isotropic, a
// torque opposite the ball's rotation relative to the plate instead of a frictionloss on each of
// the ball's own axes: the spin leak is gone with the friction still there, and the improved
// estimator meets 1 mm/m on every set.
TEST_P(PaperSet, IsotropicDryBearingMeetsOneMillimetrePerMetre) {
  Scenario scenario = LoadPaperSet(GetParam());
  scenario.end_effector.ball_bearing_model = "isotropic";
  Scenario paper = scenario;
  scenario.estimator.tilt_compensation = true;
  scenario.estimator.attitude_pairing = "window_mean";
  const EndOfPath e_paper = FlyToTheEnd(paper, GetParam() + " isotropic dry bearing, paper");
  const EndOfPath end = FlyToTheEnd(scenario, GetParam() + " isotropic dry bearing");
  if (HasFailure()) return;
  std::printf(
      "%s, isotropic dry bearing: paper %.2f mm/m, tilt_compensation + window_mean %.2f mm/m, "
      "spin leak %.3f mm\n",
      GetParam().c_str(), 1e3 * e_paper.error_per_m(), 1e3 * end.error_per_m(),
      1e3 * end.spin_leak_S.norm());
  EXPECT_LT(end.spin_leak_S.norm(), 2e-4)
      << GetParam() << ": spin leak [m] with the isotropic dry bearing";
  EXPECT_LT(end.error_per_m(), 0.001)
      << GetParam()
      << ": TCP error per metre, isotropic dry bearing, tilt_compensation + window_mean";
}

INSTANTIATE_TEST_SUITE_P(TableII, PaperSet,
                         ::testing::Values("set1_line_0deg", "set2_line_0deg", "set3_line_15deg",
                                           "set4_line_-10deg", "set5_sine_0deg"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '-') c = 'm';
                           }
                           return name;
                         });

// the default mission flying a path of `type` (line, sine, circle, rectangle) with the given
// trajectory sizes and a sine amplitude of 0.15 m; `extra` adds top-level scenario keys
Scenario ShapeScenario(const std::string& type, const std::string& sizes, double duration_s,
                       const std::string& extra = "") {
  return LoadScenarioString("name: " + type + "\nduration_s: " + std::to_string(duration_s) +
                                "\nmission: {trajectory: {type: " + type + ", " + sizes +
                                ", amplitude_m: 0.15}}\n" + extra,
                            type + ".yaml");
}

struct ShapeCase {
  std::string type;
  double wall_yaw_deg;
  double speed_mps;
};

// The bearing model across path shapes, wall angles and speeds (measured on the envelope soak,
// docs/results/envelope.md): with MuJoCo's per-axis frictionloss the ball's friction torque is
// not opposite its rotation relative to the plate, so a path that keeps turning (the circle)
// leaves the ball spinning about the wall normal, and the pitched plate's sensor reads that spin
// as travel. The isotropic bearing (the default) leaves the paper's odometry within its
// closed-loop bound on every shape. Noise-free sensors, the paper's estimator.
class BearingModelPath : public ::testing::TestWithParam<ShapeCase> {};

TEST_P(BearingModelPath, IsotropicBearingKeepsThePapersOdometryOnEveryShape) {
  const ShapeCase& c = GetParam();
  char what[96];
  std::snprintf(what, sizeof(what), "%s, wall %+.0f deg, %.2f m/s", c.type.c_str(), c.wall_yaw_deg,
                c.speed_mps);
  const Scenario isotropic = NoiseFree(ShapeScenario(
      c.type,
      "length_m: 1.0, height_m: 0.4, radius_m: 0.3, speed_mps: " + std::to_string(c.speed_mps), 120,
      "wall: {yaw_deg: " + std::to_string(c.wall_yaw_deg) + "}\n"));
  Scenario per_dof = isotropic;
  per_dof.end_effector.ball_bearing_model = "per_dof";
  const EndOfPath e_per_dof = FlyToTheEnd(per_dof, std::string(what) + ", per_dof bearing");
  const EndOfPath e_isotropic = FlyToTheEnd(isotropic, std::string(what) + ", isotropic bearing");
  if (HasFailure()) return;
  std::printf(
      "%s (%.2f m): noise-free odometry error per metre, per_dof bearing %.2f mm/m (spin leak "
      "%.2f mm), isotropic %.2f mm/m (spin leak %.3f mm)\n",
      what, e_isotropic.true_length_m, 1e3 * e_per_dof.error_per_m(),
      1e3 * e_per_dof.spin_leak_S.norm(), 1e3 * e_isotropic.error_per_m(),
      1e3 * e_isotropic.spin_leak_S.norm());
  EXPECT_LT(e_isotropic.error_S.norm(), OdometryBoundM(e_isotropic.true_length_m))
      << what << ": TCP odometry error at the end of the path [m], isotropic bearing";
  EXPECT_LT(e_isotropic.spin_leak_S.norm(), 2e-4) << what << ": spin leak [m], isotropic bearing";
  if (c.type == "circle") {
    // the artefact the bound must see (0 deg, 0.1 m/s: 23 mm/m, 46 mm of spin leak over 1.96 m);
    // if this fails, the per_dof model no longer spins the ball on a circle: re-measure the README
    EXPECT_GT(e_per_dof.error_S.norm(), OdometryBoundM(e_per_dof.true_length_m))
        << what << ": TCP odometry error at the end of the path [m], per_dof bearing";
  }
}

// the four shapes at the paper's 0 deg and 0.1 m/s, then the circle and the sine toward the
// envelope's limits (walls +-20 deg of its +-25, 0.05-0.25 m/s)
INSTANTIATE_TEST_SUITE_P(
    Shapes, BearingModelPath,
    ::testing::Values(ShapeCase{"line", 0.0, 0.1}, ShapeCase{"sine", 0.0, 0.1},
                      ShapeCase{"circle", 0.0, 0.1}, ShapeCase{"rectangle", 0.0, 0.1},
                      ShapeCase{"circle", 20.0, 0.25}, ShapeCase{"circle", -20.0, 0.05},
                      ShapeCase{"sine", 15.0, 0.2}),
    [](const ::testing::TestParamInfo<ShapeCase>& info) {
      const ShapeCase& c = info.param;
      return c.type + (c.wall_yaw_deg < 0 ? "_m" : "_p") +
             std::to_string(static_cast<int>(std::abs(c.wall_yaw_deg))) + "deg_" +
             std::to_string(static_cast<int>(std::lround(1000 * c.speed_mps))) + "mmps";
    });

struct AlignmentCase {
  double wall_yaw_deg;
  double initial_offset_deg;
};

class Alignment : public ::testing::TestWithParam<AlignmentCase> {};

TEST_P(Alignment, ConvergesFromLargeInitialAngles) {
  const AlignmentCase c = GetParam();
  Scenario scenario = LoadScenarioString(
      "name: align\nduration_s: 80\nmission: {trajectory: {type: line, length_m: 0.3}}\n",
      "align.yaml");
  scenario.wall.yaw_deg = c.wall_yaw_deg;
  scenario.vehicle.start_yaw_deg = 180.0 + c.wall_yaw_deg + c.initial_offset_deg;
  const Flight flight = Fly(scenario);
  ASSERT_TRUE(flight.result.ok) << flight.result.failure;
  EXPECT_TRUE(flight.result.mission_complete) << "mission reached DONE";
  ASSERT_GE(flight.result.t_aligned_us, 0) << "alignment gate never passed";
  const std::vector<Sample> follow = InState(flight, MissionState::kFollow);
  ASSERT_FALSE(follow.empty()) << "never reached FOLLOW";
  for (const Sample& s : follow) {
    EXPECT_LT(std::abs(s.theta_rad) * kRadToDeg, scenario.mission.align_gate_deg)
        << "|theta| during FOLLOW on the " << c.wall_yaw_deg << " deg wall from "
        << c.initial_offset_deg << " deg at t = " << s.t_s;
  }
}

INSTANTIATE_TEST_SUITE_P(Walls, Alignment,
                         ::testing::Values(AlignmentCase{0, 20}, AlignmentCase{0, -20},
                                           AlignmentCase{15, 20}, AlignmentCase{15, -20},
                                           AlignmentCase{-15, 20}, AlignmentCase{-15, -20},
                                           AlignmentCase{30, 20}, AlignmentCase{30, -20}),
                         [](const ::testing::TestParamInfo<AlignmentCase>& info) {
                           auto name = [](double deg) {
                             return (deg < 0 ? "minus" : "plus") +
                                    std::to_string(static_cast<int>(std::abs(deg)));
                           };
                           return "wall_" + name(info.param.wall_yaw_deg) + "_offset_" +
                                  name(info.param.initial_offset_deg);
                         });

TEST(DistanceControl, HoldsTheCompressionOnALongLine) {
  Scenario scenario = LoadPaperSet("set2_line_0deg");
  scenario.mission.trajectory.length_m = 3.0;
  scenario.wall.width_m = 8.0;
  scenario.duration_s = 120.0;
  const Flight flight = Fly(scenario);
  ASSERT_TRUE(flight.result.ok) << flight.result.failure;
  const std::vector<Sample> follow = InState(flight, MissionState::kFollow);
  ASSERT_GT(follow.size(), 400u);
  // documented: the compression converges to the setpoint within 15 s of the path start (the PID
  // offset acts through the position loop's velocity integrator); after that it stays within
  // 0.5 mm
  const double settle_s = follow.front().t_s + 15.0;
  for (const Sample& s : follow) {
    if (s.t_s < settle_s) continue;
    EXPECT_NEAR(s.d_m, scenario.mission.d_setpoint_m, 0.0005)
        << "d vs its setpoint at t = " << s.t_s << " s";
  }
}

class Tracking : public ::testing::TestWithParam<std::string> {};

TEST_P(Tracking, EveryTrajectoryTypeIsTrackedOnTheWall) {
  Scenario scenario = ShapeScenario(GetParam(), "length_m: 0.6, height_m: 0.3, radius_m: 0.2", 100);
  const Flight flight = Fly(scenario);
  ASSERT_TRUE(flight.result.ok) << flight.result.failure;
  EXPECT_TRUE(flight.result.mission_complete) << GetParam() << ": mission reached DONE";
  const std::vector<Sample> follow = InState(flight, MissionState::kFollow);
  ASSERT_GT(follow.size(), 50u);
  double squares = 0.0, worst = 0.0;
  for (const Sample& s : follow) {
    const Eigen::Vector2d error(s.p_SO_track.x() - s.p_SO_des.x(),
                                s.p_SO_track.z() - s.p_SO_des.z());
    squares += error.squaredNorm();
    worst = std::max(worst, error.norm());
  }
  const double rms = std::sqrt(squares / follow.size());
  // documented bounds (docs/wall-following.md): 2 cm RMS, 5 cm worst case in the wall plane
  EXPECT_LT(rms, 0.02) << GetParam() << ": RMS tracking error of the TCP in the wall plane [m]";
  EXPECT_LT(worst, 0.05) << GetParam() << ": worst tracking error of the TCP [m]";
}

INSTANTIATE_TEST_SUITE_P(Types, Tracking, ::testing::Values("line", "sine", "circle", "rectangle"));

}  // namespace
}  // namespace tacsim::sim
