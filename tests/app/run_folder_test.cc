// WriteFileAtomic and PrepareRunFolder when the output cannot be written: a folder under a regular
// file, /proc, a full disk (/dev/full behind the temporary name) and a file-size limit that cuts a
// write short (EFBIG, the way a disk filling up mid-write looks). We run as root, so no case may
// rely on permission bits. Every failure must be an OutputError (exit status 1) naming the path
// and the reason, and must leave neither a partial file under the final name nor the temporary.
#include "campaign/run_folder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tacsim::app {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class RunFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tacsim_run_folder_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string Read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  // the OutputError message of `f`, or a failure when it throws nothing or something else
  template <typename F>
  static std::string OutputErrorOf(F&& f) {
    try {
      f();
    } catch (const OutputError& e) {
      return e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "expected an OutputError, got: " << e.what();
      return "";
    }
    ADD_FAILURE() << "expected an OutputError, nothing was thrown";
    return "";
  }

  fs::path dir_;
};

TEST_F(RunFolderTest, WritesTheFileAndLeavesNoTemporary) {
  const fs::path path = dir_ / "metrics.json";
  WriteFileAtomic(path.string(), "{}\n");
  EXPECT_EQ(Read(path), "{}\n");
  EXPECT_FALSE(fs::exists(dir_ / "metrics.json.tmp")) << "temporary file left behind";
}

TEST_F(RunFolderTest, FolderUnderARegularFileIsAnOutputErrorNamingThePath) {
  std::ofstream(dir_ / "a_file") << "x";
  const std::string path = (dir_ / "a_file" / "metrics.json").string();
  const std::string message = OutputErrorOf([&] { WriteFileAtomic(path, "{}\n"); });
  EXPECT_THAT(message, HasSubstr(path));
  EXPECT_THAT(message, HasSubstr("Not a directory"));

  const std::string run_dir = (dir_ / "a_file" / "run").string();
  const std::string prepare = OutputErrorOf([&] { PrepareRunFolder(run_dir, false); });
  EXPECT_THAT(prepare, HasSubstr(run_dir));
  EXPECT_THAT(prepare, HasSubstr("Not a directory"));
}

TEST_F(RunFolderTest, UnwritableExistingFolderFailsBeforeTheRun) {
  // /proc/self exists and takes no new files, even from root
  const std::string message = OutputErrorOf([] { PrepareRunFolder("/proc/self", true); });
  EXPECT_THAT(message, HasSubstr("/proc/self: cannot write in run folder"));
  // /proc accepts no new folder either
  EXPECT_THAT(OutputErrorOf([] { PrepareRunFolder("/proc/tacsim-test", false); }),
              HasSubstr("/proc/tacsim-test: cannot create run folder"));
}

TEST_F(RunFolderTest, NonEmptyFolderIsBadInputNotAnOutputError) {
  std::ofstream(dir_ / "old.txt") << "x";
  try {
    PrepareRunFolder(dir_.string(), false);
    ADD_FAILURE() << "a non-empty folder was accepted without --force";
  } catch (const OutputError& e) {
    ADD_FAILURE() << "a non-empty folder is bad input (exit 2), not an OutputError: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("use --force"));
  }
  PrepareRunFolder(dir_.string(), true);
  EXPECT_FALSE(fs::exists(dir_ / ".tacsim-write-test")) << "write probe left behind";
}

TEST_F(RunFolderTest, FullDiskKeepsThePreviousFileAndRemovesTheTemporary) {
  const fs::path path = dir_ / "summary.md";
  WriteFileAtomic(path.string(), "complete old summary\n");
  // every write to /dev/full fails with ENOSPC
  fs::create_symlink("/dev/full", dir_ / "summary.md.tmp");
  const std::string message =
      OutputErrorOf([&] { WriteFileAtomic(path.string(), std::string(100000, 'x')); });
  EXPECT_THAT(message, HasSubstr(path.string()));
  EXPECT_THAT(message, HasSubstr("No space left on device"));
  EXPECT_EQ(Read(path), "complete old summary\n") << "the previous complete file was replaced";
  EXPECT_FALSE(fs::is_symlink(dir_ / "summary.md.tmp")) << "temporary file left behind";
  EXPECT_TRUE(fs::exists("/dev/full"));
}

TEST_F(RunFolderTest, WriteCutShortLeavesNoPartialFile) {
  // a file-size limit makes write() stop part-way (EFBIG) like a disk that fills up mid-file;
  // SIGXFSZ would kill the test otherwise
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit old_limit{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  rlimit limit = old_limit;
  limit.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  const fs::path path = dir_ / "model.xml";
  const std::string message =
      OutputErrorOf([&] { WriteFileAtomic(path.string(), std::string(1 << 20, 'x')); });
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_THAT(message, HasSubstr(path.string() + ": write failed: File too large"));
  EXPECT_FALSE(fs::exists(path)) << "a partial file has the final name";
  EXPECT_FALSE(fs::exists(dir_ / "model.xml.tmp")) << "partial temporary file left behind";
}

}  // namespace
}  // namespace tacsim::app
