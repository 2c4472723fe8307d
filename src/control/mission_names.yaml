# The names of the mission's states, events and outcomes (control/mission_types.h includes the
# generated "control/mission_names.h"): each once, with what it means. events.csv, metrics.json,
# the logs' mission_state and the docs use these words. tacsim_param_gen (tools/param_gen) writes
# the header at build time.
namespace: tacsim::control
doc: "The wall-following mission's states, events and outcomes (control/mission.h), each name
  once with its meaning."
enums:
  - name: MissionState
    table: kMissionStates
    doc: "Mission states, in the order a nominal flight passes them."
    values:
      - name: IDLE
        doc: "before the first Step after Reset"
      - name: TAKEOFF
        doc: "climb takeoff_altitude_m above the start, hover takeoff_hover_s"
      - name: APPROACH
        doc: "setpoint moves toward the approach target behind the expected wall"
      - name: CONTACT
        doc: "the one tick of first stable contact: t_c, wall frame latched"
      - name: ALIGN
        doc: "yaw law pivots the body about the contact point until |theta| < gate"
      - name: FOLLOW
        doc: "trajectory in S (eq 14), yaw law and distance PID running"
      - name: LOST_CONTACT
        doc: "contact lost during kAlign/kFollow: re-approach along -y_S"
      - name: DEPART
        doc: "back off depart_distance_m along +y_S (or back along the approach)"
      - name: LAND
        doc: "descend to the take-off height"
      - name: DONE
        doc: "on the ground; setpoint held"
  - name: MissionEventType
    table: kMissionEventTypes
    doc: "What happened in a mission tick (events.csv's event column)."
    values:
      - name: state_changed
        doc: "from -> to"
      - name: contact_detected
        doc: "first stable contact (t_c); the wall frame is valid from now"
      - name: aligned
        doc: "|theta| < align_gate_deg the first time (at contact if alignment off)"
      - name: trajectory_started
        doc: "trajectory time 0"
      - name: trajectory_finished
        doc: "the path is complete"
      - name: contact_lost
        doc: "|d| small and no trackball motion for contact_lost_s"
      - name: contact_regained
        doc: "|d| > epsilon_JS for contact_regain_hold_s after a loss"
      - name: approach_timeout
        doc: "no stable contact within approach_timeout_s after the ramp ended"
      - name: align_timeout
        doc: "|theta| above the gate for align_timeout_s"
      - name: recovery_failed
        doc: "re-approach of reapproach_max_m without regaining contact"
      - name: approach_turn
        doc: "|theta| above approach_turn_deg in the approach: probe and turn"
      - name: approach_turn_reversed
        doc: "the approach turn made |theta| grow: it turns the other way"
  - name: MissionOutcome
    table: kMissionOutcomes
    doc: "Why the mission ended (or that it has not yet). An abort is latched by the mission when
      it happens; kCompleted needs the path flown to its end and the vehicle landed (kDone)."
    values:
      - name: in_progress
        doc: "not done yet (the run reports duration_elapsed if it stops here)"
      - name: completed
        doc: "path finished, departed and landed"
      - name: approach_timeout
        doc: "no stable contact within mission.approach_timeout_s"
      - name: align_timeout
        doc: "|theta| stayed above the gate for mission.align_timeout_s"
      - name: recovery_failed
        doc: "a contact loss whose re-approach gave up (mission.reapproach_max_m)"
