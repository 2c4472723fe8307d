#include "metrics/slip_scoring.h"

#include <algorithm>

namespace tacsim::metrics {

void FinishSlipScore(SlipDetectionScore* s) {
  const int flagged = s->true_positive + s->false_positive;
  const int slipping = s->true_positive + s->false_negative;
  s->precision = flagged > 0 ? static_cast<double>(s->true_positive) / flagged : -1.0;
  s->recall = slipping > 0 ? static_cast<double>(s->true_positive) / slipping : -1.0;
  s->flagged_per_100 = s->samples > 0 ? 100.0 * flagged / s->samples : 0.0;
}

SlipDetectionScore ScoreSlipDetection(const std::vector<LogRow>& rows, const PhaseTimes& phase,
                                      double truth_speed_mps) {
  SlipDetectionScore score;
  score.truth_speed_mps = truth_speed_mps;
  for (size_t i = 1; i < rows.size(); ++i) {
    const LogRow& row = rows[i];
    if (phase.t_contact_us < 0 || row.t_us <= phase.t_contact_us) continue;
    if (phase.t_end_us >= 0 && row.t_us >= phase.t_end_us) continue;
    if (!row.est_valid) continue;
    const double window_s = 1e-6 * static_cast<double>(row.t_us - rows[i - 1].t_us);
    if (window_s <= 0.0) continue;
    ++score.samples;
    const double speed_x19 = row.true_slip_m[0] / window_s;
    const double speed_x13 = row.true_slip_m[1] / window_s;
    const bool truly_slipping = std::max(speed_x19, speed_x13) > truth_speed_mps;
    const bool flagged = row.est_slip != 0;
    if (flagged && truly_slipping) {
      ++score.true_positive;
      const int worst_ball = speed_x19 >= speed_x13 ? 1 : 2;
      if (row.est_slip == worst_ball) ++score.ball_correct;
    } else if (flagged) {
      ++score.false_positive;
    } else if (truly_slipping) {
      ++score.false_negative;
    }
  }
  FinishSlipScore(&score);
  return score;
}

}  // namespace tacsim::metrics
