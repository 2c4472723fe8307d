#pragma once
// The per-run figures (scripts/plot_run.py) and the report pages (scripts/report_html.py) of
// `tacsim report`: the data files they draw from and their commands, which run in the report's
// one plotting process with the campaign's figures (PlotRunner::RunAll).

#include <string>
#include <vector>

#include "campaign/run_inputs.h"
#include "metrics/phase_samples.h"
#include "metrics/report_figures.h"
#include "metrics/track_errors.h"

namespace tacsim::app {

/// {script, args...}, as PlotRunner::RunAll takes it.
using PlotCommand = std::vector<std::string>;

/// The marks of a failed rotary read in `scenario`'s flights: raw 0 reads theta = -zero *
/// resolution, the zero taken at take-off on the ground (the hinge's rest-angle jitter and the
/// read noise move it); only while one of its encoder_read_failure faults is active.
metrics::EncoderFailureMark EncoderFailures(const Scenario& scenario);

/// Writes one run's figure data into `page_dir`/plots/data and returns the command that draws
/// `page_dir`/plots/run_timeline.svg and run_paths.svg. `samples` empty (no contact phase): the
/// timeline only has data. @throws OutputError when the data cannot be written.
PlotCommand RunFigureCommand(const LoadedRun& run, const metrics::PhaseSamples& samples,
                             const std::vector<metrics::SegmentError>& segments,
                             const std::string& page_dir);

/// The command writing `out`/report.html: `kind` "batch" (with one page per run in its page
/// folder), "run" or "sweep"; `source` holds the runs (`tacsim report --out` writes elsewhere).
PlotCommand ReportHtmlCommand(const std::string& kind, const std::string& out,
                              const std::string& source);

}  // namespace tacsim::app
