// How a companion-computer node (a ROS 2 node, say) wraps the installed flight stack: sample
// callbacks keep the newest sample of each stream and flag it new, a 1 kHz timer steps the stack
// and sends its rotor thrusts. No ROS is needed to build it; the callbacks are where a node's
// subscriptions would land. main() drives the node with a synthetic stream and checks that the
// stack declares the motion capture lost exactly when flight_control.mocap_timeout_s says.

#include <cstdio>

#include "onboard/flight_stack.h"

namespace {

class CompanionNode {
 public:
  explicit CompanionNode(const tacsim::onboard::FlightStackConfig& config) : stack_(config) {}

  void Arm(const tacsim::control::MissionSetup& setup) { stack_.Arm(setup); }

  // subscriptions
  void OnTrackballs(const tacsim::TrackballSample& x19, const tacsim::TrackballSample& x13) {
    latest_.trackball[0] = x19;
    latest_.trackball[1] = x13;
    fresh_.trackball[0] = fresh_.trackball[1] = true;
  }
  void OnJoints(const tacsim::JointSample& joints) {
    latest_.joints = joints;
    fresh_.joints = true;
  }
  void OnEeAttitude(const tacsim::AttitudeSample& attitude) {
    latest_.ee_attitude = attitude;
    fresh_.ee_attitude = true;
  }
  void OnBodyImu(const tacsim::ImuSample& imu, const tacsim::AttitudeSample& attitude) {
    latest_.body_imu = imu;
    latest_.body_attitude = attitude;
    fresh_.body_imu = fresh_.body_attitude = true;
  }
  void OnMocap(const tacsim::MocapSample& body) {
    latest_.mocap_body = body;
    fresh_.mocap_body = true;
  }

  // the 1 kHz timer: one stack step, then the thrusts go to the flight controller's mixer output
  const tacsim::onboard::FlightStackOutput& OnTimer(tacsim::Tick tick) {
    const tacsim::onboard::FlightStackOutput& out =
        stack_.Step(tick, latest_, fresh_, /*mocap_link_up=*/true);
    fresh_ = tacsim::SensorFlags();
    return out;
  }

  const tacsim::onboard::FlightStack& stack() const { return stack_; }

 private:
  tacsim::onboard::FlightStack stack_;
  tacsim::SensorReadings latest_;
  tacsim::SensorFlags fresh_;
};

}  // namespace

int main() {
  tacsim::onboard::FlightStackConfig config;  // the paper's configuration
  CompanionNode node(config);
  tacsim::control::MissionSetup setup;
  setup.p_WO_approach_target = Eigen::Vector3d(0.0, 2.0, 1.0);
  node.Arm(setup);
  // motion capture at 120 Hz for one second, then silence
  const tacsim::Tick mocap_end_tick = 1000;
  int64_t last_mocap_us = 0;
  tacsim::Tick lost_at = -1;
  for (tacsim::Tick tick = 0; tick < 3000 && lost_at < 0; ++tick) {
    const int64_t t_us = tick * 1000;
    if (tick < mocap_end_tick && t_us * 120 / 1000000 != (t_us - 1000) * 120 / 1000000) {
      tacsim::MocapSample body;
      body.t_us = t_us;
      node.OnMocap(body);
      last_mocap_us = t_us;
    }
    if (node.OnTimer(tick).feedback_loss != tacsim::onboard::FeedbackLoss::kNone) lost_at = tick;
  }
  const double timeout_s = config.flight_control.mocap_timeout_s;
  // lost at the first tick whose age exceeds the timeout
  const tacsim::Tick expected = (last_mocap_us + static_cast<int64_t>(timeout_s * 1e6)) / 1000 + 1;
  if (lost_at != expected || !node.stack().mission_started()) {
    std::printf("companion node: motion capture lost at tick %lld, expected %lld (timeout %g s)\n",
                static_cast<long long>(lost_at), static_cast<long long>(expected), timeout_s);
    return 1;
  }
  std::printf("companion node: stack stepped, motion capture lost at %lld ms as configured\n",
              static_cast<long long>(lost_at));
  return 0;
}
