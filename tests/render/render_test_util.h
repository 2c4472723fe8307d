#pragma once
// Helpers of the render integration tests: image statistics and running commands.

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace tacsim::render::testing {

/// Standard deviation of all channel values (0 for a blank image).
inline double PixelStdDev(const std::vector<unsigned char>& rgb) {
  if (rgb.empty()) return 0.0;
  double sum = 0.0, sum2 = 0.0;
  for (unsigned char v : rgb) {
    sum += v;
    sum2 += static_cast<double>(v) * v;
  }
  const double n = static_cast<double>(rgb.size());
  return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
}

/// Share of pixels whose channels differ by more than `threshold` anywhere.
inline double ChangedPixelShare(const std::vector<unsigned char>& a,
                                const std::vector<unsigned char>& b, int threshold = 24) {
  if (a.size() != b.size() || a.empty()) return 0.0;
  size_t changed = 0;
  for (size_t i = 0; i + 2 < a.size(); i += 3) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(int{a[i + c]} - int{b[i + c]}) > threshold) {
        ++changed;
        break;
      }
    }
  }
  return static_cast<double>(changed) / static_cast<double>(a.size() / 3);
}

/// Runs `command` through the shell; its stdout in `*output`; returns the exit status.
inline int RunCommand(const std::string& command, std::string* output) {
  output->clear();
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  std::array<char, 4096> buffer;
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    output->append(buffer.data(), n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// True when `program` is on the PATH.
inline bool HaveProgram(const std::string& program) {
  std::string ignored;
  return RunCommand("command -v " + program + " >/dev/null 2>&1", &ignored) == 0;
}

/// `key=value` lines of ffprobe's default writer.
inline std::map<std::string, std::string> ParseKeyValues(const std::string& text) {
  std::map<std::string, std::string> values;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    const size_t equals = line.find('=');
    if (equals != std::string::npos) values[line.substr(0, equals)] = line.substr(equals + 1);
    start = end + 1;
  }
  return values;
}

}  // namespace tacsim::render::testing
