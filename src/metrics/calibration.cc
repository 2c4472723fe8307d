#include "metrics/calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "metrics/contact_phase.h"
#include "metrics/phase_samples.h"
#include "metrics/replay.h"
#include "metrics/run_metrics.h"
#include "metrics/statistics.h"

namespace tacsim::metrics {
namespace {

double Median(std::vector<double> values) { return values.empty() ? 0.0 : Percentile(values, 50); }

}  // namespace

PooledMedians EvaluateCalibration(const std::vector<CalibrationRun>& runs, double k_scale,
                                  double phi_offset_deg, int median_window,
                                  const std::vector<double>& segment_lengths_m,
                                  bool functional_only, TruthSource truth) {
  std::vector<double> on, off;
  for (const CalibrationRun& run : runs) {
    estimator::EstimatorParams params = run.params;
    params.k_scale = k_scale;
    params.phi_offset_deg = phi_offset_deg;
    if (median_window > 0) params.median_window = median_window;
    const std::vector<LogRow> rows = ReplayEstimator(run.rows, params, run.transitions);
    const PhaseSamples samples = ExtractPhase(rows, run.phase, params.geometry, truth);
    std::vector<SegmentError> segments = AllSegmentErrors(samples, segment_lengths_m);
    if (functional_only) MarkFunctional(run.functional_increments, &segments);
    for (const SegmentError& e : segments) {
      if (functional_only && !e.functional) continue;
      on.push_back(e.on_track_pct());
      if (e.angle_defined) off.push_back(e.off_track_pct());
    }
  }
  PooledMedians medians;
  medians.on_track_pct = Median(on);
  medians.off_track_pct = Median(off);
  medians.segments = static_cast<int>(on.size());
  return medians;
}

double FindZeroOrMinimum(const std::function<double(double)>& f, double lo, double hi,
                         double tolerance) {
  // coarse scan for a sign change (the medians are monotone, but a scan also survives plateaus)
  constexpr int kScan = 16;
  double x_prev = lo, f_prev = f(lo);
  if (f_prev == 0.0) return lo;
  for (int i = 1; i <= kScan; ++i) {
    const double x = lo + (hi - lo) * i / kScan;
    const double fx = f(x);
    if (fx == 0.0) return x;
    if ((fx < 0.0) != (f_prev < 0.0)) {
      double a = x_prev, b = x, fa = f_prev;
      for (int k = 0; k < 80 && b - a > tolerance; ++k) {
        const double mid = 0.5 * (a + b);
        const double fm = f(mid);
        if (fm == 0.0) return mid;
        if ((fm < 0.0) == (fa < 0.0)) {
          a = mid;
          fa = fm;
        } else {
          b = mid;
        }
      }
      return 0.5 * (a + b);
    }
    x_prev = x;
    f_prev = fx;
  }
  // no sign change: golden-section search for the smallest |f|
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi;
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = std::abs(f(c)), fd = std::abs(f(d));
  for (int k = 0; k < 80 && b - a > tolerance; ++k) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = std::abs(f(c));
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = std::abs(f(d));
    }
  }
  return 0.5 * (a + b);
}

CalibrationResult Calibrate(const std::vector<CalibrationRun>& runs_in,
                            const CalibrationOptions& options) {
  if (runs_in.empty()) throw std::runtime_error("calibration needs at least one run");
  std::vector<CalibrationRun> runs = runs_in;
  // nothing after a run's scored phase is scored and the estimator is causal: every candidate
  // replays the rows up to the phase's end only (a third of a paper flight is the departure)
  for (CalibrationRun& run : runs) {
    if (run.phase.t_contact_us >= 0 && run.phase.t_end_us >= 0) {
      run.rows.resize(FirstRowAt(run.rows, run.phase.t_end_us));
    }
  }
  if (options.functional_only) {
    // where the odometry worked is a property of the flight: the mask of the run as flown
    for (CalibrationRun& run : runs) {
      if (!run.functional_increments.empty()) continue;
      const std::vector<LogRow> rows = ReplayEstimator(run.rows, run.params, run.transitions);
      run.functional_increments = FunctionalIncrements(
          CoverageSamples(ExtractPhase(rows, run.phase, run.params.geometry, options.truth)),
          CoverageParams{});
    }
  }
  CalibrationResult result;
  result.median_window =
      options.median_window > 0 ? options.median_window : runs.front().params.median_window;
  const double k_start = runs.front().params.k_scale;
  const double phi_start = runs.front().params.phi_offset_deg;
  const PooledMedians before =
      EvaluateCalibration(runs, k_start, phi_start, options.median_window,
                          options.segment_lengths_m, options.functional_only, options.truth);
  result.evaluations = 1;
  if (before.segments == 0) {
    throw std::runtime_error(
        "no ground-truth segment of any length in the contact phase of the runs (path too short "
        "or no contact)");
  }
  result.on_track_median_before_pct = before.on_track_pct;
  result.off_track_median_before_pct = before.off_track_pct;
  result.segments = before.segments;

  // k only scales the odometry lengths, and the offset only turns the estimated chords, so the
  // two 1-D problems are independent: k first (at the starting offset), then the offset
  const auto on_track = [&](double k) {
    ++result.evaluations;
    return EvaluateCalibration(runs, k, phi_start, options.median_window, options.segment_lengths_m,
                               options.functional_only, options.truth)
        .on_track_pct;
  };
  // search log(k) so that the relative tolerance holds over the whole range
  const double log_k = FindZeroOrMinimum([&](double u) { return on_track(std::exp(u)); },
                                         std::log(options.k_scale_min),
                                         std::log(options.k_scale_max), options.k_scale_tolerance);
  result.k_scale = std::exp(log_k);

  const auto off_track = [&](double phi_deg) {
    ++result.evaluations;
    return EvaluateCalibration(runs, result.k_scale, phi_deg, options.median_window,
                               options.segment_lengths_m, options.functional_only, options.truth)
        .off_track_pct;
  };
  result.phi_offset_deg =
      FindZeroOrMinimum(off_track, options.phi_offset_min_deg, options.phi_offset_max_deg,
                        options.phi_offset_tolerance_deg);

  const auto at_bound = [](double x, double lo, double hi) {
    return std::min(x - lo, hi - x) < 1e-4 * (hi - lo);
  };
  result.k_scale_at_bound =
      at_bound(log_k, std::log(options.k_scale_min), std::log(options.k_scale_max));
  result.phi_offset_at_bound =
      at_bound(result.phi_offset_deg, options.phi_offset_min_deg, options.phi_offset_max_deg);

  const PooledMedians after =
      EvaluateCalibration(runs, result.k_scale, result.phi_offset_deg, options.median_window,
                          options.segment_lengths_m, options.functional_only, options.truth);
  ++result.evaluations;
  result.on_track_median_after_pct = after.on_track_pct;
  result.off_track_median_after_pct = after.off_track_pct;
  return result;
}

}  // namespace tacsim::metrics
