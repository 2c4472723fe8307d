#pragma once
// A sweep file (`tacsim sweep SWEEP.yaml`, docs/sweep.md): a base scenario (file or folder), the
// axes (`key.path: [values]`, `{from, to, steps}`, `{from, to, log: true}`), the design (grid,
// random, latin_hypercube) and the trials per point. Read with yaml-cpp, every problem reported
// as `file:line:col: key: message` (ScenarioError).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/named_values.h"
#include "scenario/diagnostics.h"

namespace tacsim {

/// One axis of a sweep: the scenario key it sets and its values.
struct SweepAxis {
  std::string
      key;  ///< scenario key path, as `--set` takes it (`wall.yaw_deg`, `faults[0].severity`)
  /// a list axis: each value's YAML text (flow style), as `--set key=value` gets it
  std::vector<std::string> values;
  std::vector<SourceLocation> value_locations;  ///< where each listed value is in the sweep file
  /// a range axis (`{from, to}`): the bounds, `steps` (0: none given) and the spacing
  bool is_range = false;
  double from = 0.0;
  double to = 0.0;
  int steps = 0;
  bool log = false;
  SourceLocation where;  ///< the axis key in the sweep file
};

enum class SweepDesign { kGrid, kRandom, kLatinHypercube };

/// `design:` (`type:`) in a sweep file.
inline constexpr std::array<NamedValue<SweepDesign>, 3> kSweepDesigns = {{
    {SweepDesign::kGrid, "grid", ""},
    {SweepDesign::kRandom, "random", ""},
    {SweepDesign::kLatinHypercube, "latin_hypercube", ""},
}};
static_assert(RowsAreIndexed(kSweepDesigns), "kSweepDesigns: one row per SweepDesign");

inline const char* SweepDesignName(SweepDesign design) { return NameOf(kSweepDesigns, design); }

struct SweepSpec {
  std::string file;  ///< the sweep file as given
  std::string name;  ///< `name:`, default the file's stem
  /// `base:` resolved against the sweep file's folder (a scenario file or a folder of *.yaml)
  std::string base;
  SourceLocation base_where;
  std::vector<SweepAxis> axes;  ///< in file order
  SweepDesign design = SweepDesign::kGrid;
  int samples = 0;                      ///< random / latin_hypercube: points drawn
  uint64_t design_seed = 1;             ///< random / latin_hypercube: the draw's seed
  int trials = 1;                       ///< runs per point and base scenario
  std::optional<int64_t> seed;          ///< first seed of every point (default: the base's)
  std::vector<std::string> overrides;   ///< `set:` of every run, as `key.path=value`
  std::string metric = "coverage_pct";  ///< the figures' default metric
};

/// Reads a sweep file. @throws ScenarioError naming file:line:col and key for every problem
/// (unknown key, wrong type, an axis without values, a range without steps on a grid, ...).
SweepSpec LoadSweepFile(const std::string& path);

/// LoadSweepFile on YAML text; `file` names it in messages, relative `base:` paths are resolved
/// against `base_dir`.
SweepSpec LoadSweepString(const std::string& yaml, const std::string& file,
                          const std::string& base_dir);

}  // namespace tacsim
