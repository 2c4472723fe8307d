// The flight stack is the whole onboard software: a second FlightStack, built from the same
// configuration and fed only what the simulation's sensor models and motion-capture link
// delivered, commands the same rotor thrusts and estimates the same positions, bit for bit, at
// every tick of whole missions (closed loop, with faults and with the tactile feedback). Whatever
// the simulator did onboard outside the stack would show up here as a difference.

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "onboard/flight_stack.h"
#include "scenario/scenario_io.h"
#include "sim/simulation.h"

namespace tacsim::sim {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

void ExpectTwinReproducesTheFlight(const std::string& scenario_file) {
  const Scenario scenario =
      LoadScenarioFile(std::string(TACSIM_SOURCE_DIR) + "/scenarios/" + scenario_file);
  Simulation simulation(scenario);
  onboard::FlightStack twin(MakeFlightStackConfig(simulation.scenario(), simulation.plant()));
  int64_t ticks = 0, estimates = 0;
  while (simulation.Step()) {
    const Tick tick = simulation.tick() - 1;
    if (!twin.mission_started()) twin.Arm(simulation.flight_stack().armed_setup());
    const bool link_up = !simulation.fault_injector().sensor_faults().mocap_body.link_down;
    const onboard::FlightStackOutput& out =
        twin.Step(tick, simulation.sensors().latest(), simulation.sensors().updated(), link_up);
    const onboard::FlightStackOutput& flown = simulation.flight_stack().output();
    for (int i = 0; i < 4; ++i) {
      ASSERT_TRUE(SameBits(out.rotor_thrust_n[i], flown.rotor_thrust_n[i]))
          << scenario_file << ": rotor " << i << " thrust at tick " << tick << ": twin "
          << out.rotor_thrust_n[i] << " N, flown " << flown.rotor_thrust_n[i] << " N";
    }
    ASSERT_EQ(out.estimate_new, flown.estimate_new) << scenario_file << " tick " << tick;
    if (out.estimate_new) {
      ++estimates;
      for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(SameBits(out.estimate.p_SB[k], flown.estimate.p_SB[k]))
            << scenario_file << ": p_SB[" << k << "] at tick " << tick;
      }
    }
    ASSERT_EQ(twin.mission().state(), simulation.flight_stack().mission().state())
        << scenario_file << ": mission state at tick " << tick;
    ++ticks;
  }
  const RunResult result = simulation.Finish();
  EXPECT_EQ(result.mission_outcome, "completed") << scenario_file;
  EXPECT_GT(estimates, 100) << scenario_file << ": too few trackball samples to compare";
  EXPECT_GT(ticks, 10000) << scenario_file;
}

TEST(FlightStackTwin, ReproducesTheQuickLine) {
  ExpectTwinReproducesTheFlight("examples/quick_line.yaml");
}

TEST(FlightStackTwin, ReproducesAFlightThroughAMotionCaptureDropout) {
  ExpectTwinReproducesTheFlight("faults/mocap_dropout.yaml");
}

TEST(FlightStackTwin, ReproducesAFlightOnTheTactileFeedback) {
  ExpectTwinReproducesTheFlight("faults/contact_loss_tactile.yaml");
}

}  // namespace
}  // namespace tacsim::sim
