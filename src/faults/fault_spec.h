#pragma once
// One entry of the scenario's `faults:` list. A fault is active in [start_s, end_s) (end_s < 0 =
// to the end of the run), measured from its `anchor`: the start of the run, the first stable
// contact or the start of the path. A window anchored to an event that never happens never opens.
// The per-sample faults (tick_loss, sample_drop, encoder_read_failure) hit each draw inside the
// window with `probability`; the others act for the whole window.

#include <string>

namespace tacsim::faults {

struct FaultSpec {
  std::string type;            ///< slip | tick_loss | sample_drop | encoder_read_failure |
                               ///< contact_loss | sensor_bias | mocap_dropout
  std::string anchor = "run";  ///< run | contact | path_start: where start_s and end_s count from
  double start_s = 0.0;
  double end_s = -1.0;         ///< < 0: until the end of the run
  double probability = 1.0;    ///< per-draw probability inside the window (per-sample faults only)
  double severity = 0.5;       ///< slip: share of the ball's rolling lost against pure rolling
  std::string ball = "x19";    ///< slip: x19 | x13 | both
  double phi_bias_deg = 0.0;   ///< sensor_bias: constant phi_IMU offset
  double k_scale_error = 0.0;  ///< sensor_bias: trackball scale error (0.02 = +2 %)
  double push_force_n = 6.0;   ///< contact_loss: push-off force away from the wall [N]

  template <typename A>
  void Serialize(A* a) {
    a->Visit("type", &type,
             "slip | tick_loss | sample_drop | encoder_read_failure | "
             "contact_loss | sensor_bias | mocap_dropout");
    a->Visit("anchor", &anchor,
             "what start_s and end_s count from: run (t = 0) | contact (first stable contact) | "
             "path_start (the trajectory starts)");
    a->Visit("start_s", &start_s, "window start [s] after the anchor");
    a->Visit("end_s", &end_s, "window end [s] after the anchor, < 0 = end of run");
    a->Visit("probability", &probability,
             "per-draw probability inside the window: tick_loss per physics step, sample_drop per "
             "trackball sample, encoder_read_failure per joint message (ignored by the others)");
    a->Visit("severity", &severity,
             "slip: share of the ball's rolling lost against pure rolling (0..1): the ball has "
             "no traction for that share of every 0.2 s");
    a->Visit("ball", &ball, "slip: which trackball slides: x19 (sensing) | x13 | both");
    a->Visit("phi_bias_deg", &phi_bias_deg, "sensor_bias: phi_IMU offset [deg]");
    a->Visit("k_scale_error", &k_scale_error, "sensor_bias: trackball scale error (fraction)");
    a->Visit("push_force_n", &push_force_n,
             "contact_loss: force on the body along the wall normal, away from the wall [N]");
  }
};

}  // namespace tacsim::faults
