#include "control/contact_detector.h"

#include <cmath>

#include "core/test_defect.h"

namespace tacsim::control {
namespace {

int64_t ToMicros(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1e6)); }

}  // namespace

ContactDetector::ContactDetector(const ContactDetectorParams& params)
    : params_(params),
      hold_us_(ToMicros(params.hold_s)),
      lost_us_(ToMicros(params.lost_s)),
      regain_hold_us_(ToMicros(params.regain_hold_s)) {}

void ContactDetector::Reset(const TrackballSample& trackball) {
  s_ = State{};
  s_.counts_x0 = s_.last_counts_x = trackball.counts_x;
  s_.counts_z0 = s_.last_counts_z = trackball.counts_z;
}

ContactEvent ContactDetector::Update(int64_t t_us, const JointSample& joint,
                                     const TrackballSample& trackball) {
  const bool d_pressed = std::abs(joint.d_m) > params_.d_threshold_m;
  const double dx = static_cast<double>(trackball.counts_x - s_.counts_x0);
  const double dz = static_cast<double>(trackball.counts_z - s_.counts_z0);
  s_.trackball_displacement_m = params_.k_m_per_count * std::hypot(dx, dz);
  const bool rolling =
      trackball.counts_x != s_.last_counts_x || trackball.counts_z != s_.last_counts_z;
  s_.last_counts_x = trackball.counts_x;
  s_.last_counts_z = trackball.counts_z;
  s_.condition = d_pressed || s_.trackball_displacement_m > params_.tb_threshold_m;

  switch (s_.phase) {
    case ContactPhase::kSearching:
    case ContactPhase::kLost: {
      // first contact uses the paper's condition, a regain only the compliance
      const bool searching = s_.phase == ContactPhase::kSearching;
      const bool streak_condition = searching ? s_.condition : d_pressed;
      int64_t hold_us = searching ? hold_us_ : regain_hold_us_;
      if (searching && core::TestDefectActive(core::TestDefect::kContactDetectionLate)) {
        hold_us += 500000;
      }
      if (!streak_condition) {
        s_.condition_since_us = -1;
        return ContactEvent::kNone;
      }
      if (s_.condition_since_us < 0) s_.condition_since_us = t_us;
      if (t_us - s_.condition_since_us <= hold_us) return ContactEvent::kNone;
      s_.phase = ContactPhase::kInContact;
      s_.condition_since_us = -1;
      s_.last_evidence_us = t_us;
      return searching ? ContactEvent::kStableContact : ContactEvent::kContactRegained;
    }
    case ContactPhase::kInContact: {
      if (d_pressed || rolling) s_.last_evidence_us = t_us;
      if (t_us - s_.last_evidence_us <= lost_us_) return ContactEvent::kNone;
      if (core::TestDefectActive(core::TestDefect::kContactLossIgnored)) return ContactEvent::kNone;
      s_.phase = ContactPhase::kLost;
      s_.condition_since_us = -1;
      return ContactEvent::kContactLost;
    }
  }
  return ContactEvent::kNone;
}

}  // namespace tacsim::control
