// PlotSession (src/campaign/plot_session.cc) against the real scripts/plot_report.py and
// plot_common.py, copied into a scratch scripts folder beside small figure modules of the test's
// own: a figure is drawn while the caller goes on (the reason the session exists), a failed
// figure fails Finish without the others lost, and a python that cannot draw at all is a
// "plots skipped" case (unavailable), told apart from a failed figure.
#include "campaign/plot_session.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace tacsim::app {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const char* const kPython = "/usr/bin/python3";

// touch.py OUT TEXT: writes TEXT to OUT; fail.py: returns 1; wait_for.py GO OUT: waits (10 s at
// most) for the file GO, then writes "saw go" or "no go" to OUT
const char* const kTouch =
    "def main(argv):\n"
    "    open(argv[0], 'w').write(argv[1])\n"
    "    return 0\n";
const char* const kFail = "def main(argv):\n    return 1\n";
const char* const kWaitFor =
    "import os, time\n"
    "def main(argv):\n"
    "    for _ in range(1000):\n"
    "        if os.path.exists(argv[0]):\n"
    "            break\n"
    "        time.sleep(0.01)\n"
    "    open(argv[1], 'w').write('saw go' if os.path.exists(argv[0]) else 'no go')\n"
    "    return 0\n";

class PlotSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tacsim_plot_session_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    scripts_ = dir_ / "scripts";
    fs::create_directories(scripts_);
    for (const char* name : {"plot_report.py", "plot_common.py"}) {
      fs::copy_file(fs::path(TACSIM_SOURCE_DIR) / "scripts" / name, scripts_ / name);
    }
    Write(scripts_ / "touch.py", kTouch);
    Write(scripts_ / "fail.py", kFail);
    Write(scripts_ / "wait_for.py", kWaitFor);
    if (!PlotRunner(kPython, scripts_.string()).Available()) {
      GTEST_SKIP() << kPython << " without matplotlib (scripts/setup installs it)";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void Write(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  }
  static std::string Read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::string Out(const char* name) const { return (dir_ / name).string(); }

  fs::path dir_, scripts_;
};

TEST_F(PlotSessionTest, DrawsEveryFigureHandedOver) {
  PlotRunner runner(kPython, scripts_.string());
  PlotSession session;
  ASSERT_TRUE(session.Start(runner, {2, false})) << session.error();
  session.Submit({"touch.py", Out("a.txt"), "first"});
  session.Submit({"touch.py", Out("b.txt"), "second, with spaces and \"quotes\""});
  EXPECT_TRUE(session.Finish()) << session.error();
  EXPECT_EQ(Read(Out("a.txt")), "first");
  EXPECT_EQ(Read(Out("b.txt")), "second, with spaces and \"quotes\"")
      << "arguments reach the figure unchanged";
}

TEST_F(PlotSessionTest, AFigureIsDrawnWhileTheCallerGoesOn) {
  PlotRunner runner(kPython, scripts_.string());
  PlotSession session;
  ASSERT_TRUE(session.Start(runner, {1, false})) << session.error();
  session.Submit({"wait_for.py", Out("go"), Out("seen.txt")});
  // only after Submit has returned does the figure's condition hold
  Write(Out("go"), "");
  EXPECT_TRUE(session.Finish()) << session.error();
  EXPECT_EQ(Read(Out("seen.txt")), "saw go") << "Submit waited for the figure to be drawn";
}

TEST_F(PlotSessionTest, AFailedFigureFailsFinishAndTheOthersAreStillDrawn) {
  PlotRunner runner(kPython, scripts_.string());
  PlotSession session;
  ASSERT_TRUE(session.Start(runner, {2, false}));
  session.Submit({"fail.py"});
  session.Submit({"touch.py", Out("ok.txt"), "drawn"});
  EXPECT_FALSE(session.Finish());
  EXPECT_FALSE(session.unavailable()) << "a failed figure is not a missing python";
  EXPECT_THAT(session.error(), HasSubstr("exit status 1"));
  EXPECT_EQ(Read(Out("ok.txt")), "drawn");
}

TEST_F(PlotSessionTest, APythonThatNeverRanTheScriptIsUnavailable) {
  PlotRunner runner("/usr/bin/false", scripts_.string());
  PlotSession session;
  ASSERT_TRUE(session.Start(runner, {1, false}));
  session.Submit({"touch.py", Out("never.txt"), "x"});
  EXPECT_FALSE(session.Finish());
  EXPECT_TRUE(session.unavailable());
  EXPECT_THAT(session.error(), HasSubstr("/usr/bin/false did not run"));
  EXPECT_FALSE(fs::exists(Out("never.txt")));
}

TEST_F(PlotSessionTest, APythonWithoutMatplotlibSaysWhatToInstall) {
  // -S -I: no site-packages, so Debian's dist-packages (matplotlib, numpy) are out of reach
  const fs::path bare = dir_ / "bare_python";
  Write(bare, std::string("#!/bin/sh\nexec ") + kPython + " -S -I \"$@\"\n");
  fs::permissions(bare, fs::perms::owner_all);
  PlotRunner runner(bare.string(), scripts_.string());
  PlotSession session;
  ASSERT_TRUE(session.Start(runner, {1, false}));
  session.Submit({"touch.py", Out("never.txt"), "x"});
  EXPECT_FALSE(session.Finish());
  EXPECT_TRUE(session.unavailable());
  EXPECT_EQ(session.error(), runner.NoMatplotlibMessage());
}

TEST_F(PlotSessionTest, MissingScriptsOrPythonFailStartAsUnavailable) {
  fs::remove(scripts_ / "plot_report.py");
  PlotRunner no_script(kPython, scripts_.string());
  PlotSession without_script;
  EXPECT_FALSE(without_script.Start(no_script, {1, false}));
  EXPECT_TRUE(without_script.unavailable());
  EXPECT_THAT(without_script.error(), HasSubstr("plot_report.py not found"));

  PlotRunner no_python("/nonexistent/python3", (fs::path(TACSIM_SOURCE_DIR) / "scripts").string());
  PlotSession without_python;
  EXPECT_FALSE(without_python.Start(no_python, {1, false}));
  EXPECT_TRUE(without_python.unavailable());
  EXPECT_THAT(without_python.error(), HasSubstr("cannot run /nonexistent/python3"));
}

TEST_F(PlotSessionTest, AnUnfinishedSessionStillDrawsWhatItWasGiven) {
  {
    PlotRunner runner(kPython, scripts_.string());
    PlotSession session;
    ASSERT_TRUE(session.Start(runner, {1, false}));
    session.Submit({"touch.py", Out("late.txt"), "drawn at the end of scope"});
  }  // the destructor ends the input and waits
  EXPECT_EQ(Read(Out("late.txt")), "drawn at the end of scope");
}

}  // namespace
}  // namespace tacsim::app
