// Integration: the approach turn on the wall where a soft spring's first touch pushes the body
// the wrong way (k = 280 N/m, a -15 deg wall, the take-off heading jittered): the turn starts
// in the wrong direction, sees |theta| grow and reverses, and the mission completes. With the
// reversal off the same turn gives up (approach_timeout) before the clearance runs out: the
// vehicle's outline stays clear of the wall, measured by the crash check's own geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "scenario/scenario_io.h"
#include "sim/simulation.h"
#include "sim/wall_clearance.h"

namespace tacsim::sim {
namespace {

Scenario SoftSpringOnTurnedWall(const std::string& extra_mission_keys) {
  return LoadScenarioString(
      "name: soft_spring_turned_wall\nseed: 1\nduration_s: 90\nwall: {yaw_deg: -15}\n"
      "end_effector: {spring_stiffness_npm: 280}\nrandomize: {initial_yaw_deg: 20}\n"
      "mission:\n  trajectory: {type: circle, radius_m: 0.2, speed_mps: 0.1}\n" +
          extra_mission_keys,
      "<approach turn test>");
}

struct TurnFlight {
  RunResult result;
  double nearest_clearance_m = 1.0;  ///< smallest clearance of the vehicle's geoms to the wall
  int Count(const std::string& type) const {
    return static_cast<int>(std::count_if(result.events.begin(), result.events.end(),
                                          [&](const RunEvent& e) { return e.type == type; }));
  }
};

TurnFlight Fly(const Scenario& scenario) {
  Simulation simulation(scenario);
  TurnFlight flight;
  const MujocoWorld& world = simulation.plant().world();
  while (simulation.Step()) {
    const double penetration_m = VehicleWallPenetration(world.model(), world.data(), world.ids());
    flight.nearest_clearance_m = std::min(flight.nearest_clearance_m, -penetration_m);
  }
  flight.result = simulation.Finish();
  return flight;
}

TEST(ApproachTurn, WrongWayTurnReversesAndTheMissionCompletes) {
  const TurnFlight flight = Fly(SoftSpringOnTurnedWall(""));
  EXPECT_TRUE(flight.result.ok) << "run failed: " << flight.result.failure;
  EXPECT_EQ(flight.result.mission_outcome, "completed") << "mission outcome";
  EXPECT_EQ(flight.Count("approach_turn"), 1) << "approach turns";
  EXPECT_EQ(flight.Count("approach_turn_reversed"), 1) << "the turn went the wrong way first";
  RecordProperty("nearest_clearance_m", std::to_string(flight.nearest_clearance_m));
}

TEST(ApproachTurn, WithoutTheReversalTheTurnGivesUpBeforeTheClearanceRunsOut) {
  const TurnFlight flight = Fly(SoftSpringOnTurnedWall("  approach_turn_reverse_deg: 0\n"));
  EXPECT_TRUE(flight.result.ok) << "run failed: " << flight.result.failure;
  EXPECT_EQ(flight.result.mission_outcome, "approach_timeout") << "mission outcome";
  EXPECT_EQ(flight.Count("approach_turn_reversed"), 0);
  // approach_turn_clearance_m is 3 cm from the wall the plate lies on; the body tilts and
  // the plate is not quite flat, so the crash check's own clearance is allowed 1 cm less
  EXPECT_GT(flight.nearest_clearance_m, 0.02)
      << "closest approach of the frame, a rotor disk or a leg to the wall [m]";
  RecordProperty("nearest_clearance_m", std::to_string(flight.nearest_clearance_m));
}

}  // namespace
}  // namespace tacsim::sim
