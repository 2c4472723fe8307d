#pragma once
// Causal running median over the last `window` samples, in fixed storage (no allocation, no
// exceptions), for the paper's 3-sample median on the trackball increments (section VI-B).

#include <algorithm>
#include <array>

namespace tacsim::estimator {

/// Largest supported median window (odd).
constexpr int kMaxMedianWindow = 9;

/// Running median of the last `window()` pushed values. The history starts filled with a fill
/// value (0 for increments: the ball at rest), so the output of a causal odd window w is the
/// centred median delayed by (w - 1) / 2 samples and a pulse of constant increments keeps its sum.
/// Odd windows give the true median; an even window gives the lower of the two middle values.
template <typename T, int kMaxWindow = kMaxMedianWindow>
class MedianFilter {
  static_assert(kMaxWindow >= 1, "the window holds at least one sample");

 public:
  // not explicit: a State struct holding one is value-initialised from {} (resets by value)
  MedianFilter() { Reset(1, T{}); }
  explicit MedianFilter(int window, T fill = T{}) { Reset(window, fill); }

  /// Sets the window (clamped to [1, kMaxWindow]) and fills the history with `fill`.
  void Reset(int window, T fill = T{}) {
    window_ = std::clamp(window, 1, kMaxWindow);
    history_.fill(fill);
    next_ = 0;
  }

  /// Appends `value` and returns the median of the last window() values.
  T Push(T value) {
    history_[next_] = value;
    next_ = (next_ + 1) % window_;
    // insertion sort of at most kMaxWindow values: cheap and allocation free
    std::array<T, kMaxWindow> sorted;
    for (int i = 0; i < window_; ++i) {
      const T v = history_[i];
      int j = i;
      for (; j > 0 && v < sorted[j - 1]; --j) sorted[j] = sorted[j - 1];
      sorted[j] = v;
    }
    return sorted[(window_ - 1) / 2];
  }

  /// The value pushed delay_samples() pushes ago: the centre of the window the last Push saw.
  T Centre() const { return history_[(next_ - 1 - delay_samples() + 2 * window_) % window_]; }

  int window() const { return window_; }
  /// Samples by which the output lags the centred median: (window - 1) / 2.
  int delay_samples() const { return (window_ - 1) / 2; }

 private:
  std::array<T, kMaxWindow> history_{};
  int window_ = 1;
  int next_ = 0;  ///< slot of the next push in [0, window_)
};

}  // namespace tacsim::estimator
