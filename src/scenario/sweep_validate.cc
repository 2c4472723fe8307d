#include "scenario/sweep_validate.h"

#include <algorithm>

#include "scenario/scenario_io.h"

namespace tacsim {
namespace {

// where the axis' value `value` is written in the sweep file (a listed value, else the axis key)
SourceLocation ValueLocation(const SweepAxis& axis, const std::string& value) {
  for (size_t i = 0; i < axis.values.size() && i < axis.value_locations.size(); ++i) {
    if (axis.values[i] == value) return axis.value_locations[i];
  }
  return axis.where;
}

std::string PointText(const SweepSpec& spec, const SweepPoint& point) {
  std::string text = "sweep point " + std::to_string(point.index);
  for (size_t a = 0; a < spec.axes.size() && a < point.values.size(); ++a) {
    text += (a == 0 ? ": " : ", ") + spec.axes[a].key + "=" + point.values[a];
  }
  return text;
}

}  // namespace

Scenario LoadSweepPoint(const SweepSpec& spec, const std::string& file, const SweepPoint& point) {
  std::vector<std::string> overrides = spec.overrides;
  const std::vector<std::string> axis_sets = point.Overrides(spec.axes);
  overrides.insert(overrides.end(), axis_sets.begin(), axis_sets.end());
  std::vector<Diagnostic> warnings;  // reported by the runs themselves
  try {
    return LoadScenarioFile(file, overrides, nullptr, &warnings);
  } catch (const ScenarioError& e) {
    std::vector<Diagnostic> diagnostics;
    for (Diagnostic d : e.diagnostics()) {
      bool from_axis = false;
      for (size_t a = 0; a < spec.axes.size(); ++a) {
        const std::string origin = "--set " + axis_sets[a];
        if (d.where.file == origin) {
          if (d.key_path.empty()) d.key_path = spec.axes[a].key;
          // a misspelt key is wrong whatever the value: once, at the axis key
          if (d.message.rfind("unknown key", 0) == 0) {
            d.where = spec.axes[a].where;
          } else {
            d.where = ValueLocation(spec.axes[a], point.values[a]);
            d.message += " (at " + axis_sets[a] + ")";
          }
          from_axis = true;
          break;
        }
      }
      if (!from_axis) {
        if (d.where.file.rfind("--set ", 0) == 0) d.where = SourceLocation{spec.file, 0, 0};
        d.message += " (" + PointText(spec, point) + ")";
      }
      diagnostics.push_back(std::move(d));
    }
    throw ScenarioError(std::move(diagnostics));
  }
}

}  // namespace tacsim
