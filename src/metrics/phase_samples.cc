#include "metrics/phase_samples.h"

#include "metrics/track_errors.h"

namespace tacsim::metrics {

PhaseSamples ExtractPhase(const std::vector<LogRow>& all_rows, const PhaseTimes& phase,
                          const EeGeometry& geometry, TruthSource source) {
  PhaseSamples samples;
  if (phase.t_contact_us < 0) return samples;
  const size_t first = FirstRowAt(all_rows, phase.t_contact_us);
  const size_t end = phase.t_end_us < 0 ? all_rows.size() : FirstRowAt(all_rows, phase.t_end_us);
  if (first >= end) return samples;
  samples.rows.assign(all_rows.begin() + first, all_rows.begin() + end);
  samples.truth = WallFrameTruthFrom(samples.rows, samples.rows.front().t_us, geometry, source);
  samples.frame = TrueWallFrameAt(samples.rows.front(), geometry, source);
  const size_t n = samples.rows.size();
  samples.p_true_xz.resize(n);
  samples.p_est_xz.resize(n);
  samples.s_true_m.resize(n);
  for (size_t i = 0; i < n; ++i) {
    samples.p_true_xz[i] = WallPlane(samples.truth[i].p_SO);
    samples.p_est_xz[i] = WallPlane(samples.rows[i].p_SO_est);
    samples.s_true_m[i] =
        i == 0 ? 0.0
               : samples.s_true_m[i - 1] + (samples.p_true_xz[i] - samples.p_true_xz[i - 1]).norm();
  }
  return samples;
}

}  // namespace tacsim::metrics
