// Drives the installed flight stack with the samples a simulated flight recorded
// (`tacsim run --flight-record`: flight_record.txt) and checks that it answers exactly as it did
// in the simulator: the same four rotor thrusts at every tick, the same estimates (p_SO, p_SB)
// at every trackball sample and the same mission state, compared bit for bit. Nothing of the
// simulator is linked; this is the loop a companion computer would run on live samples.
//
// Usage: flight_replay FLIGHT_RECORD   (exit 0: reproduced; 1: a difference; 2: unreadable)

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "onboard/flight_record.h"
#include "onboard/flight_stack.h"

namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return SameBits(a.x(), b.x()) && SameBits(a.y(), b.y()) && SameBits(a.z(), b.z());
}

int Mismatch(tacsim::Tick tick, const std::string& what) {
  std::cerr << "flight_replay: tick " << tick << ": " << what << " differs from the recording\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: flight_replay FLIGHT_RECORD\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "flight_replay: cannot open " << argv[1] << "\n";
    return 2;
  }
  using tacsim::onboard::FlightRecordReader;
  FlightRecordReader reader;
  std::unique_ptr<tacsim::onboard::FlightStack> stack;
  tacsim::SensorReadings latest;  // the newest sample of each stream, as the stack was handed
  bool link_up = true;
  std::array<double, 4> thrust_n{0.0, 0.0, 0.0, 0.0};  // the recorded answer in force
  int mission_state = 0;
  tacsim::Tick next_tick = 0;
  long estimates = 0;
  for (std::string line; std::getline(in, line);) {
    FlightRecordReader::LineKind kind;
    std::string error;
    if (!reader.ReadLine(line, &kind, &error)) {
      std::cerr << argv[1] << ": " << error << "\n";
      return 2;
    }
    if (kind == FlightRecordReader::LineKind::kHeader) continue;
    if (!stack) {
      stack = std::make_unique<tacsim::onboard::FlightStack>(reader.config());
      stack->Arm(reader.setup());
    }
    const tacsim::onboard::FlightRecordTick& recorded = reader.tick();
    // the ticks in between: stepped with nothing new, and the answer did not change
    for (; next_tick < recorded.tick; ++next_tick) {
      const auto& out = stack->Step(next_tick, latest, tacsim::SensorFlags(), link_up);
      for (int i = 0; i < 4; ++i) {
        if (!SameBits(out.rotor_thrust_n[i], thrust_n[i])) return Mismatch(next_tick, "thrust");
      }
      if (static_cast<int>(stack->mission().state()) != mission_state) {
        return Mismatch(next_tick, "mission state");
      }
    }
    // the streams new at this tick replace their samples; the others keep theirs
    const tacsim::SensorFlags& fresh = recorded.fresh;
    const tacsim::SensorReadings& s = recorded.latest;
    if (fresh.trackball[0]) {
      latest.trackball[0] = s.trackball[0];
      latest.trackball[1] = s.trackball[1];
    }
    if (fresh.joints) latest.joints = s.joints;
    if (fresh.ee_attitude) latest.ee_attitude = s.ee_attitude;
    if (fresh.body_imu) latest.body_imu = s.body_imu;
    if (fresh.body_attitude) latest.body_attitude = s.body_attitude;
    if (fresh.mocap_body) latest.mocap_body = s.mocap_body;
    link_up = recorded.mocap_link_up;
    const auto& out = stack->Step(recorded.tick, latest, fresh, link_up);
    thrust_n = recorded.rotor_thrust_n;
    mission_state = recorded.mission_state;
    for (int i = 0; i < 4; ++i) {
      if (!SameBits(out.rotor_thrust_n[i], thrust_n[i])) return Mismatch(recorded.tick, "thrust");
    }
    if (static_cast<int>(stack->mission().state()) != mission_state) {
      return Mismatch(recorded.tick, "mission state");
    }
    if (out.estimate_new != recorded.estimate_new) return Mismatch(recorded.tick, "estimate");
    if (out.estimate_new) {
      ++estimates;
      if (out.estimate.valid != recorded.estimate_valid ||
          !SameBits(out.estimate.p_SO, recorded.p_SO) ||
          !SameBits(out.estimate.p_SB, recorded.p_SB)) {
        return Mismatch(recorded.tick, "estimate (p_SO, p_SB)");
      }
    }
    next_tick = recorded.tick + 1;
  }
  if (!stack || estimates == 0) {
    std::cerr << "flight_replay: " << argv[1] << " holds no estimated tick\n";
    return 2;
  }
  std::printf("flight_replay: %lld ticks and %ld estimates reproduced bit for bit\n",
              static_cast<long long>(next_tick), estimates);
  return 0;
}
