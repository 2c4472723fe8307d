#pragma once
// One entry of the scenario's `faults:` list. A fault is active in [start_s, end_s) (end_s < 0 =
// to the end of the run), measured from its `anchor`: the start of the run, the first stable
// contact or the start of the path. A window anchored to an event that never happens never opens.
// The per-sample faults (FaultTypeInfo::per_sample: tick_loss, sample_drop, encoder_read_failure)
// hit each draw inside the window with `probability`; the others act for the whole window. The
// fields are documented by their Visit strings (`tacsim keys`).

#include <string>

#include "faults/fault_type.h"

namespace tacsim::faults {

struct FaultSpec {
  std::string type;
  std::string anchor = "run";
  double start_s = 0.0;
  double end_s = -1.0;
  double probability = 1.0;
  double severity = 0.5;
  std::string ball = "x19";
  double phi_bias_deg = 0.0;
  double k_scale_error = 0.0;
  double push_force_n = 6.0;

  template <typename A>
  void Serialize(A* a) {
    static const std::string kTypeDoc = JoinNames(kFaultTypes);
    static const std::string kAnchorDoc =
        "what start_s and end_s count from: " + JoinNamesWithDocs(kFaultAnchors);
    static const std::string kBallDoc =
        "slip: which trackball slides: " + JoinNamesWithDocs(kFaultBalls);
    a->Visit("type", &type, kTypeDoc.c_str());
    a->Visit("anchor", &anchor, kAnchorDoc.c_str());
    a->Visit("start_s", &start_s, "window start [s] after the anchor");
    a->Visit("end_s", &end_s, "window end [s] after the anchor, < 0 = end of run");
    a->Visit("probability", &probability,
             "per-draw probability inside the window: tick_loss per physics step, sample_drop per "
             "trackball sample, encoder_read_failure per joint message (ignored by the others)");
    a->Visit("severity", &severity,
             "slip: share of the ball's rolling lost against pure rolling (0..1): the ball has "
             "no traction for that share of every 0.2 s");
    a->Visit("ball", &ball, kBallDoc.c_str());
    a->Visit("phi_bias_deg", &phi_bias_deg, "sensor_bias: constant phi_IMU offset [deg]");
    a->Visit("k_scale_error", &k_scale_error,
             "sensor_bias: trackball scale error, a fraction (0.02 = +2 %)");
    a->Visit("push_force_n", &push_force_n,
             "contact_loss: force on the body along the wall normal, away from the wall [N]");
  }
};

}  // namespace tacsim::faults
