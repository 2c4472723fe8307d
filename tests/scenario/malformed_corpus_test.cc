// The corpus of malformed scenario files in tests/scenario/malformed/: each file has one error
// kind and a comment line `# expected error: LINE:COL: key.path: message` (or `# expected
// error: message` for errors without a position). Every file must fail with a ScenarioError
// that names the file and contains that message, and no other error.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "scenario/scenario_io.h"

namespace tacsim {
namespace {

using ::testing::HasSubstr;

const char kCorpus[] = TACSIM_SOURCE_DIR "/tests/scenario/malformed";
const char kMarker[] = "# expected error: ";

std::string ExpectedError(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(kMarker, 0) == 0) return line.substr(sizeof(kMarker) - 1);
  }
  return "";
}

std::vector<std::string> CorpusFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

GTEST_TEST(MalformedCorpusTest, EveryMalformedFileIsRejectedWithItsMessage) {
  const std::vector<std::string> files = CorpusFiles();
  EXPECT_GE(files.size(), 20u);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    const std::string expected = ExpectedError(path);
    ASSERT_FALSE(expected.empty()) << "no '" << kMarker << "' line";
    try {
      LoadScenarioFile(path);
      ADD_FAILURE() << "loaded without error";
    } catch (const ScenarioError& e) {
      const std::string name = std::filesystem::path(path).filename().string();
      EXPECT_THAT(e.what(), HasSubstr(name));
      EXPECT_EQ(e.diagnostics().size(), 1u) << e.what();  // one error kind per file
      const bool has_position = std::isdigit(static_cast<unsigned char>(expected[0])) != 0;
      EXPECT_THAT(e.what(), HasSubstr(path + (has_position ? ":" : ": ") + expected));
    }
  }
}

}  // namespace
}  // namespace tacsim
