#pragma once
// Contact detection (paper section IV-A) plus the contact-loss and regain logic that the
// authors' planner lacks.
//
// - first stable contact: (|d| > epsilon_JS OR trackball displacement since Reset > epsilon_TB)
//   held continuously for more than t_e; a false tick re-arms the timer. The trackball term is
//   the norm of the cumulative counts since Reset times k (the driver's position since setZero,
//   as the authors' code uses it), so once 3 cm have been rolled away it stays true.
// - loss (in contact): |d| <= epsilon_JS AND the trackball counts unchanged for longer than
//   lost_s.
// - regain (after a loss): |d| > epsilon_JS held for more than regain_hold_s. The trackball term
//   is not used: its cumulative value is meaningless once the path has started.

#include <cstdint>

#include "control/mission_params.h"
#include "core/samples.h"

namespace tacsim::control {

// ContactDetectorParams: a view of MissionParams (control/mission_params.yaml)

enum class ContactEvent { kNone, kStableContact, kContactLost, kContactRegained };

enum class ContactPhase {
  kSearching,  ///< waiting for the first stable contact
  kInContact,  ///< stable contact (first or regained)
  kLost,       ///< contact lost, waiting for the regain condition
};

class ContactDetector {
 public:
  explicit ContactDetector(const ContactDetectorParams& params);

  /// Back to kSearching with the timers disarmed; `trackball` becomes the origin of the trackball
  /// displacement (the driver's setZero).
  void Reset(const TrackballSample& trackball);

  /// One planner tick at t_us with the latest samples. Returns the edge that happened, if any.
  ContactEvent Update(int64_t t_us, const JointSample& joint, const TrackballSample& trackball);

  ContactPhase phase() const { return s_.phase; }
  bool in_contact() const { return s_.phase == ContactPhase::kInContact; }
  /// The paper's contact condition at the last Update.
  bool condition() const { return s_.condition; }
  /// Trackball displacement since Reset at the last Update [m].
  double trackball_displacement_m() const { return s_.trackball_displacement_m; }

 private:
  /// Everything Reset clears; Reset assigns State{} and then the trackball origin.
  struct State {
    ContactPhase phase = ContactPhase::kSearching;
    int64_t counts_x0 = 0;
    int64_t counts_z0 = 0;
    int64_t last_counts_x = 0;
    int64_t last_counts_z = 0;
    bool condition = false;
    double trackball_displacement_m = 0.0;
    int64_t condition_since_us = -1;  ///< start of the current true streak, -1 = none
    int64_t last_evidence_us = 0;     ///< last tick with |d| or trackball motion
  };

  // configuration and the hold times derived from it [us]
  ContactDetectorParams params_;
  int64_t hold_us_ = 0;
  int64_t lost_us_ = 0;
  int64_t regain_hold_us_ = 0;
  State s_;
};

}  // namespace tacsim::control
