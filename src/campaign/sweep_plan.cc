#include "campaign/sweep_plan.h"

#include <filesystem>
#include <set>
#include <stdexcept>

#include "scenario/envelope.h"
#include "scenario/sweep_validate.h"

namespace tacsim::app {
namespace fs = std::filesystem;

SweepPlan MakeSweepPlan(const SweepSpec& spec) {
  SweepPlan result;
  result.points = ExpandSweep(spec);
  if (result.points.empty()) throw std::invalid_argument(spec.file + ": the sweep has no points");
  result.plan.scenario_files = ScenarioFilesOf(spec.base);
  SweepManifest& m = result.manifest;
  m.file = fs::absolute(spec.file).lexically_normal().string();
  m.name = spec.name;
  m.design = SweepDesignName(spec.design);
  m.metric = spec.metric;
  for (const SweepAxis& axis : spec.axes) m.axes.push_back(axis.key);
  for (const SweepPoint& point : result.points) m.points.push_back(point.values);

  const int width =
      std::max<int>(3, static_cast<int>(std::to_string(result.points.size() - 1).size()));
  std::vector<Diagnostic> errors;
  std::set<std::string> seen_errors, seen_warnings, dirs;
  for (const SweepPoint& point : result.points) {
    std::string label = std::to_string(point.index);
    label = "p" +
            std::string(static_cast<size_t>(width) - std::min<size_t>(width, label.size()), '0') +
            label;
    for (const std::string& file : result.plan.scenario_files) {
      Scenario scenario;
      try {
        scenario = LoadSweepPoint(spec, file, point);
      } catch (const ScenarioError& e) {
        for (const Diagnostic& d : e.diagnostics()) {
          // one bad axis value or base key spoils many points: report it once, at its first point
          const std::string same = d.where.ToString() + "|" + d.key_path + "|" +
                                   d.message.substr(0, d.message.find(" (sweep point "));
          if (seen_errors.insert(same).second) errors.push_back(d);
        }
        continue;
      }
      for (const std::string& warning : EnvelopeWarnings(scenario)) {
        if (seen_warnings.insert(warning).second) {
          result.plan.warnings.push_back(label + " (" + file + "): " + warning);
        }
      }
      const int64_t first_seed = spec.seed.value_or(scenario.seed);
      for (int t = 0; t < spec.trials; ++t) {
        PlannedRun run;
        run.index = static_cast<int>(result.plan.runs.size());
        run.scenario_file = file;
        run.name = scenario.name;
        run.seed = first_seed + t;
        run.point = point.index;
        run.overrides = point.Overrides(spec.axes);
        run.dir = label + "-" + run.name + "-seed" + std::to_string(run.seed);
        if (!dirs.insert(run.dir).second) {
          throw std::invalid_argument(file + ": run folder " + run.dir +
                                      " twice in the sweep (two scenarios with the same name?)");
        }
        result.plan.runs.push_back(std::move(run));
      }
    }
  }
  if (!errors.empty()) {
    SortDiagnostics(&errors);
    throw ScenarioError(std::move(errors));
  }
  return result;
}

}  // namespace tacsim::app
