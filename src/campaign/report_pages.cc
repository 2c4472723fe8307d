#include "campaign/report_pages.h"

#include <algorithm>
#include <filesystem>

#include "campaign/run_folder.h"
#include "core/rotation.h"
#include "faults/fault_type.h"
#include "metrics/figure_text.h"
#include "metrics/run_figures.h"

namespace tacsim::app {
namespace fs = std::filesystem;

metrics::EncoderFailureMark EncoderFailures(const Scenario& scenario) {
  metrics::EncoderFailureMark mark;
  for (size_t i = 0; i < scenario.faults.size() && i < 32; ++i) {
    if (faults::ParseFaultType(scenario.faults[i].type) == faults::FaultType::kEncoderReadFailure) {
      mark.fault_mask |= 1u << i;
    }
  }
  const sensors::EncoderParams& encoder = scenario.sensors.encoders;
  const double resolution = 2.0 * kPi / std::max(1, encoder.rotary_counts_per_rev);
  mark.theta_rad = WrapAngle(-encoder.rotary_zero_offset_counts * resolution);
  mark.tolerance_rad = scenario.randomize.hinge_rest_deg * kDegToRad +
                       (4.0 * encoder.rotary_noise_counts + 2.0) * resolution;
  return mark;
}

PlotCommand RunFigureCommand(const LoadedRun& run, const metrics::PhaseSamples& samples,
                             const std::vector<metrics::SegmentError>& segments,
                             const std::string& page_dir) {
  const fs::path plots = fs::path(page_dir) / "plots";
  const fs::path data = plots / "data";
  std::error_code error;
  fs::create_directories(data, error);
  if (error) throw OutputError(data.string() + ": cannot create: " + error.message());
  WriteFileAtomic((data / "run_timeline.csv").string(),
                  metrics::RunTimelineCsv(run.rows, samples, EncoderFailures(run.scenario)));
  WriteFileAtomic((data / "run_wall_path.csv").string(), metrics::RunWallPathCsv(samples));
  WriteFileAtomic((data / "run_segments.csv").string(), metrics::RunSegmentsCsv(samples, segments));
  WriteFileAtomic((data / "run_top_view.csv").string(), metrics::Fig10TopViewCsv(samples));
  const auto seconds = [](int64_t t_us) { return metrics::FigureNum(1e-6 * t_us); };
  PlotCommand command = {"plot_run.py", data.string(), plots.string(), "--title",
                         fs::path(run.dir).filename().string()};
  const fs::path events = fs::path(run.dir) / "events.csv";
  if (fs::exists(events, error)) command.insert(command.end(), {"--events", events.string()});
  const metrics::PhaseTimes& phase = run.phase;
  if (phase.t_contact_us >= 0)
    command.insert(command.end(), {"--t-contact", seconds(phase.t_contact_us)});
  if (phase.t_aligned_us >= 0)
    command.insert(command.end(), {"--t-aligned", seconds(phase.t_aligned_us)});
  if (phase.t_end_us >= 0) command.insert(command.end(), {"--t-end", seconds(phase.t_end_us)});
  command.insert(command.end(),
                 {"--band-deg", metrics::FigureNum(run.scenario.mission.align_band_deg)});
  if (!samples.empty()) {
    command.insert(command.end(),
                   {"--wall-x", metrics::FigureNum(samples.frame.p_WS.x()), "--wall-y",
                    metrics::FigureNum(samples.frame.p_WS.y()), "--wall-yaw-deg",
                    metrics::FigureNum(YawOf(samples.frame.R_WS) * kRadToDeg)});
  }
  return command;
}

PlotCommand ReportHtmlCommand(const std::string& kind, const std::string& out,
                              const std::string& source) {
  return {"report_html.py", kind, out, "--source", source};
}

}  // namespace tacsim::app
