// How a batch reads the end of a run (src/campaign/run_outcome.h): the status words of
// campaign/run_status.h written by the batch for a run that left no metrics.json, and read back.
#include "campaign/run_outcome.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "campaign/run_status.h"
#include "temp_folder_test.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

class RunOutcomeTest : public TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    fs::create_directories(dir_ / "run");
    std::ofstream(dir_ / "run.log") << "first line\nlast words of the run\n";
    run_.name = "quick";
    run_.seed = 3;
    run_.dir = "run";
  }
  std::string RunDir() const { return (dir_ / "run").string(); }
  std::string LogPath() const { return (dir_ / "run.log").string(); }

  PlannedRun run_;
};

TEST_F(RunOutcomeTest, AKilledRunIsCrashedAndItsRecordReadsBackTheSame) {
  ChildResult child;
  child.signal = SIGKILL;
  const RunOutcome outcome = FinishRun(run_, RunDir(), LogPath(), child);
  EXPECT_FALSE(outcome.ok);
  EXPECT_EQ(outcome.status, "crashed") << "status of a run killed by a signal";
  EXPECT_NE(outcome.reason.find("killed by signal 9"), std::string::npos) << outcome.reason;
  const std::optional<RunOutcome> record = ReadFailureRecord(RunDir());
  ASSERT_TRUE(record.has_value()) << "run_failure.json written";
  EXPECT_EQ(record->status, outcome.status);
  EXPECT_EQ(record->reason, outcome.reason);
}

TEST_F(RunOutcomeTest, AnExitWithoutMetricsIsNoMetricsWithTheLogsLastLine) {
  ChildResult child;
  child.exit_code = 1;
  const RunOutcome outcome = FinishRun(run_, RunDir(), LogPath(), child);
  EXPECT_FALSE(outcome.ok);
  EXPECT_EQ(outcome.status, "no_metrics") << "status of a run that exited without metrics.json";
  EXPECT_NE(outcome.reason.find("exit status 1 without metrics.json: last words of the run"),
            std::string::npos)
      << outcome.reason;
  EXPECT_EQ(ReadFailureRecord(RunDir())->status, "no_metrics");
}

TEST_F(RunOutcomeTest, OnlyStatusOkIsOk) {
  for (const auto& row : kRunStatuses) {
    std::ofstream(fs::path(RunDir()) / "metrics.json")
        << nlohmann::json{{"name", "quick"}, {"status", row.name}}.dump();
    EXPECT_EQ(ReadCompleteRun(RunDir()).ok, row.value == RunStatus::kOk) << "status " << row.name;
  }
  EXPECT_FALSE(IsOk("")) << "no status";
  EXPECT_FALSE(IsOk("OK")) << "another word";
}

}  // namespace
}  // namespace tacsim::app
