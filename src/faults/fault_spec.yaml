# The schema of "faults/fault_spec.h": each field once (key, type, default, doc).
# tacsim_param_gen (tools/param_gen; the format at the top of param_gen.cc) writes that header
# into the build tree at build time (docs/architecture.md, "Configuration").
namespace: tacsim::faults
doc: "One entry of the scenario's `faults:` list. A fault is active in [start_s, end_s) (end_s < 0
  = to the end of the run), measured from its `anchor`: the start of the run, the first stable
  contact or the start of the path. A window anchored to an event that never happens never opens.
  The per-sample faults (FaultTypeInfo::per_sample: tick_loss, sample_drop, encoder_read_failure)
  hit each draw inside the window with `probability`; the others act for the whole window."
includes: [faults/fault_type.h]
structs:
  - name: FaultSpec
    fields:
      - key: type
        type: std::string
        choices: kFaultTypes
        choice_docs: false
      - key: anchor
        type: std::string
        default: run
        doc: "what start_s and end_s count from: "
        choices: kFaultAnchors
      - key: start_s
        type: double
        default: 0.0
        doc: "window start [s] after the anchor"
      - key: end_s
        type: double
        default: -1.0
        doc: "window end [s] after the anchor, < 0 = end of run"
      - key: probability
        type: double
        default: 1.0
        doc: "per-draw probability inside the window: tick_loss per physics step, sample_drop per
          trackball sample, encoder_read_failure per joint message (ignored by the others)"
      - key: severity
        type: double
        default: 0.5
        doc: "slip: share of the ball's rolling lost against pure rolling (0..1): the ball has no
          traction for that share of every 0.2 s"
      - key: ball
        type: std::string
        default: x19
        doc: "slip: which trackball slides: "
        choices: kFaultBalls
      - key: phi_bias_deg
        type: double
        default: 0.0
        doc: "sensor_bias: constant phi_IMU offset [deg]"
      - key: k_scale_error
        type: double
        default: 0.0
        doc: "sensor_bias: trackball scale error, a fraction (0.02 = +2 %)"
      - key: push_force_n
        type: double
        default: 6.0
        doc: "contact_loss: force on the body along the wall normal, away from the wall [N]"
