// Integration: `tacsim view --screenshot` starts the GLFW viewer under Xvfb, renders N frames
// and writes a non-blank PNG. Skipped without xvfb-run or when the viewer reports that no
// display or GL context is available (exit 3).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "render/png_io.h"
#include "render_test_util.h"

namespace tacsim::render {
namespace {

namespace fs = std::filesystem;

TEST(Viewer, StartsUnderXvfbAndSavesANonBlankScreenshot) {
  if (!testing::HaveProgram("xvfb-run")) GTEST_SKIP() << "xvfb-run not installed";
  const fs::path screenshot = fs::path(RENDER_TEST_OUT) / "viewer_screenshot.png";
  fs::create_directories(screenshot.parent_path());
  fs::remove(screenshot);
  const std::string command = std::string("xvfb-run -a '") + TACSIM_BINARY + "' view '" +
                              TACSIM_SOURCE_DIR +
                              "/tests/render/data/render_short.yaml' --width 320 --height 240 "
                              "--camera follow --screenshot '" +
                              screenshot.string() + "' --frames 12 2>&1";
  std::string output;
  const int status = testing::RunCommand(command, &output);
  if (status == 3) GTEST_SKIP() << "viewer unavailable here: " << output;
  ASSERT_EQ(status, 0) << output;
  std::vector<unsigned char> rgb;
  int width = 0, height = 0;
  std::string error;
  ASSERT_TRUE(ReadPng(screenshot.string(), &rgb, &width, &height, &error)) << error;
  EXPECT_EQ(width, 320);
  EXPECT_EQ(height, 240);
  EXPECT_GT(testing::PixelStdDev(rgb), 10.0);
}

}  // namespace
}  // namespace tacsim::render
