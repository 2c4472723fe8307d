#pragma once
// The points of a sweep: the axes' values combined by the design. A grid is every combination
// (the first axis varies slowest); random draws each axis independently; a Latin hypercube cuts
// every axis into `samples` equal strata and uses each stratum once. The draws come from the
// design seed alone (SplitMix64 mapped to [0, 1), no std:: distributions), so a sweep expands to
// the same points on every machine.

#include <string>
#include <vector>

#include "scenario/sweep_spec.h"

namespace tacsim {

/// One point of a sweep: a value per axis.
struct SweepPoint {
  int index = 0;                    ///< 0-based, in design order
  std::vector<std::string> values;  ///< YAML text of each axis' value, in axis order

  /// `key.path=value` for every axis, as `--set` takes them.
  std::vector<std::string> Overrides(const std::vector<SweepAxis>& axes) const;
};

/// The listed values of a discrete axis: a list as given, a range with steps spaced linearly
/// (or geometrically with log: true), ends included. Empty for a continuous range (no steps).
std::vector<std::string> AxisValues(const SweepAxis& axis);

/// The points of `spec` in design order.
std::vector<SweepPoint> ExpandSweep(const SweepSpec& spec);

/// A sampled continuous value as text: 6 significant digits (the value the run gets is exactly
/// the one written in sweep.csv).
std::string SampleText(double value);

}  // namespace tacsim
