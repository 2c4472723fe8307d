#pragma once
// One line of `tacsim check` per evaluated band: "  FAIL on_track_pct@0.1.p90 = 6.4, want <= 5".

#include <string>

#include "metrics/expect_check.h"

namespace tacsim::app {

/// The indented line of `check` (the verdict, the metric, the measured value, the bound, why).
std::string BandLine(const metrics::BandCheck& check);

}  // namespace tacsim::app
