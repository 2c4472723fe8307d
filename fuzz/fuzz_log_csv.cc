// libFuzzer target: the logs `tacsim replay` reads, in both layouts (a tacsim log.csv and the
// real-flight CSV of docs/metrics.md), then what replay does with the rows (the estimator replay
// and the run metrics). Bad input must come back as a std::runtime_error naming file:line;
// any other exception, a crash, a hang, a leak or undefined behaviour is a finding. Rows that
// parse must also survive WriteLogCsv -> ReadLogCsv unchanged (replay writes them back out).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "estimator/estimator_params.h"
#include "metrics/contact_phase.h"
#include "metrics/flight_csv.h"
#include "metrics/replay.h"
#include "metrics/run_log.h"
#include "metrics/run_metrics.h"

namespace {

// `tacsim replay` with the default estimator parameters and no events.csv
void Replay(const std::vector<tacsim::metrics::LogRow>& rows) {
  namespace m = tacsim::metrics;
  const tacsim::estimator::EstimatorParams params;
  const std::vector<m::LogRow> replayed =
      m::ReplayEstimator(rows, params, m::TransitionsFromLog(rows));
  m::ComputeRunMetrics(replayed, m::PhaseTimesFromLog(rows), params.geometry);
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// the rows written out and read back write out the same text
void CheckRoundTrip(const std::vector<tacsim::metrics::LogRow>& rows) {
  namespace m = tacsim::metrics;
  // one scratch file per process, removed at exit
  struct ScratchFile {
    std::string path = (std::filesystem::temp_directory_path() /
                        ("tacsim_fuzz_log_" + std::to_string(getpid()) + ".csv"))
                           .string();
    ~ScratchFile() { std::remove(path.c_str()); }
  };
  static const ScratchFile scratch;
  const std::string& path = scratch.path;
  m::WriteLogCsv(rows, path);
  const std::string first = ReadAll(path);
  std::vector<m::LogRow> again;
  try {
    again = m::ReadLogCsv(path);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "written log does not read back: %s\n", e.what());
    std::abort();
  }
  m::WriteLogCsv(again, path);
  if (ReadAll(path) != first) {
    std::fprintf(stderr, "log changed in a write/read round trip\n");
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    std::istringstream in(text);
    const std::vector<tacsim::metrics::LogRow> rows = tacsim::metrics::ParseLogCsv(in, "fuzz.csv");
    CheckRoundTrip(rows);
    Replay(rows);
  } catch (const std::runtime_error&) {
  }
  try {
    std::istringstream in(text);
    tacsim::metrics::FlightCsvOptions options;
    options.t_contact_s = 10.0;  // used when the file has no in_contact column
    const std::vector<tacsim::metrics::LogRow> rows =
        tacsim::metrics::ParseFlightCsv(in, "fuzz.csv", options);
    CheckRoundTrip(rows);
    Replay(rows);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
