// Sweep files: axis parsing, grid / random / Latin-hypercube expansion and the file:line:col
// messages of bad axes (scenario/sweep_spec.h, sweep_design.h, sweep_validate.h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "scenario/sweep_design.h"
#include "scenario/sweep_spec.h"
#include "scenario/sweep_validate.h"

namespace tacsim {
namespace {
namespace fs = std::filesystem;

// a folder with a minimal base scenario, base.yaml
class SweepFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("tacsim_sweep_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ofstream(dir_ / "base.yaml") << "name: base\nseed: 5\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  SweepSpec Load(const std::string& yaml) {
    return LoadSweepString(yaml, "sweep.yaml", dir_.string());
  }
  // the diagnostics of LoadSweepString (the test fails when it does not throw)
  std::vector<std::string> SpecErrors(const std::string& yaml) {
    try {
      Load(yaml);
    } catch (const ScenarioError& e) {
      std::vector<std::string> lines;
      for (const Diagnostic& d : e.diagnostics()) lines.push_back(d.ToString());
      return lines;
    }
    ADD_FAILURE() << "no error for:\n" << yaml;
    return {};
  }
  // every distinct problem of loading the base at every point
  std::vector<std::string> PointErrors(const SweepSpec& spec) {
    std::set<std::string> lines;
    for (const SweepPoint& point : ExpandSweep(spec)) {
      try {
        LoadSweepPoint(spec, spec.base, point);
      } catch (const ScenarioError& e) {
        for (const Diagnostic& d : e.diagnostics()) lines.insert(d.ToString());
      }
    }
    return {lines.begin(), lines.end()};
  }

  fs::path dir_;
};

TEST_F(SweepFileTest, ReadsListAndRangeAxesInFileOrder) {
  const SweepSpec spec = Load(
      "base: base.yaml\n"
      "trials: 3\n"
      "seed: 40\n"
      "set: {duration_s: 30}\n"
      "axes:\n"
      "  wall.yaw_deg: [0, 10, 20]\n"
      "  mission.trajectory.speed_mps: {from: 0.05, to: 0.2, steps: 4}\n"
      "  wall.friction: {from: 0.1, to: 10, steps: 3, log: true}\n");
  ASSERT_EQ(spec.axes.size(), 3u);
  EXPECT_EQ(spec.name, "sweep");
  EXPECT_EQ(spec.base, (dir_ / "base.yaml").lexically_normal().string());
  EXPECT_EQ(spec.trials, 3);
  ASSERT_TRUE(spec.seed.has_value());
  EXPECT_EQ(*spec.seed, 40);
  EXPECT_EQ(spec.overrides, std::vector<std::string>{"duration_s=30"});
  EXPECT_EQ(spec.axes[0].key, "wall.yaw_deg");
  EXPECT_EQ(AxisValues(spec.axes[0]), (std::vector<std::string>{"0", "10", "20"}));
  // linear steps, ends included, in their short decimal form
  EXPECT_EQ(AxisValues(spec.axes[1]), (std::vector<std::string>{"0.05", "0.1", "0.15", "0.2"}));
  // geometric steps: 0.1, 1, 10
  EXPECT_EQ(AxisValues(spec.axes[2]), (std::vector<std::string>{"0.1", "1", "10"}));
  // between the ends of a log range, 4 significant digits: 0.2 * 6^(1/3) = 0.36342...
  SweepAxis log_axis = spec.axes[2];
  log_axis.from = 0.2;
  log_axis.to = 1.2;
  log_axis.steps = 4;
  EXPECT_EQ(AxisValues(log_axis), (std::vector<std::string>{"0.2", "0.3634", "0.6604", "1.2"}));
  EXPECT_EQ(spec.axes[0].where.ToString(), "sweep.yaml:6:3");
  EXPECT_EQ(spec.axes[0].value_locations[2].ToString(), "sweep.yaml:6:25");
}

TEST_F(SweepFileTest, GridIsEveryCombinationWithTheLastAxisFastest) {
  const SweepSpec spec = Load(
      "base: base.yaml\n"
      "axes:\n"
      "  wall.yaw_deg: [0, 10]\n"
      "  mission.trajectory.speed_mps: [0.05, 0.1, 0.2]\n");
  const std::vector<SweepPoint> points = ExpandSweep(spec);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].values, (std::vector<std::string>{"0", "0.05"}));
  EXPECT_EQ(points[2].values, (std::vector<std::string>{"0", "0.2"}));
  EXPECT_EQ(points[3].values, (std::vector<std::string>{"10", "0.05"}));
  EXPECT_EQ(points[5].Overrides(spec.axes),
            (std::vector<std::string>{"wall.yaw_deg=10", "mission.trajectory.speed_mps=0.2"}));
  std::set<std::vector<std::string>> distinct;
  for (const SweepPoint& p : points) distinct.insert(p.values);
  EXPECT_EQ(distinct.size(), 6u) << "a grid point twice";
}

TEST_F(SweepFileTest, LatinHypercubeUsesEveryStratumOfEveryAxisOnce) {
  const std::string yaml =
      "base: base.yaml\n"
      "design: {type: latin_hypercube, samples: 10, seed: 7}\n"
      "axes:\n"
      "  wall.yaw_deg: {from: -20, to: 20}\n"
      "  wall.friction: {from: 0.1, to: 10, log: true}\n";
  const SweepSpec spec = Load(yaml);
  const std::vector<SweepPoint> points = ExpandSweep(spec);
  ASSERT_EQ(points.size(), 10u);
  std::set<int> yaw_strata, friction_strata;
  for (const SweepPoint& p : points) {
    const double yaw = std::stod(p.values[0]);
    const double friction = std::stod(p.values[1]);
    ASSERT_GE(yaw, -20.0);
    ASSERT_LE(yaw, 20.0);
    ASSERT_GE(friction, 0.1 * (1 - 1e-6));
    ASSERT_LE(friction, 10.0 * (1 + 1e-6));
    yaw_strata.insert(static_cast<int>(std::floor((yaw + 20.0) / 40.0 * 10)));
    // the log axis is stratified in log space
    friction_strata.insert(static_cast<int>(std::floor(std::log10(friction / 0.1) / 2.0 * 10)));
  }
  EXPECT_EQ(yaw_strata.size(), 10u) << "wall.yaw_deg: a stratum used twice";
  EXPECT_EQ(friction_strata.size(), 10u) << "wall.friction (log): a stratum used twice";
  // the seed alone decides the points
  EXPECT_EQ(ExpandSweep(Load(yaml))[3].values, points[3].values);
  SweepSpec other = spec;
  other.design_seed = 8;
  EXPECT_NE(ExpandSweep(other)[0].values, points[0].values);
}

TEST_F(SweepFileTest, RandomDrawsInsideTheRangeAndFromTheList) {
  const SweepSpec spec = Load(
      "base: base.yaml\n"
      "design: {type: random, samples: 50, seed: 3}\n"
      "axes:\n"
      "  wall.yaw_deg: {from: 0, to: 5}\n"
      "  mission.trajectory.type: [line, sine]\n");
  std::set<std::string> types;
  for (const SweepPoint& p : ExpandSweep(spec)) {
    const double yaw = std::stod(p.values[0]);
    EXPECT_GE(yaw, 0.0);
    EXPECT_LE(yaw, 5.0);
    types.insert(p.values[1]);
  }
  EXPECT_EQ(types, (std::set<std::string>{"line", "sine"}));
}

TEST_F(SweepFileTest, BadSweepFilesNameLineColumnAndKey) {
  EXPECT_EQ(SpecErrors("base: base.yaml\naxes:\n  wall.yaw_deg: {from: 0, to: 10}\n"),
            std::vector<std::string>{"sweep.yaml:3:17: axes.wall.yaw_deg: a range on a grid needs "
                                     "steps (the number of values, ends included)"});
  const std::vector<std::string> typo =
      SpecErrors("base: base.yaml\ntrails: 3\naxes:\n  wall.yaw_deg: [0]\n");
  ASSERT_EQ(typo.size(), 1u);
  EXPECT_EQ(
      typo[0].rfind("sweep.yaml:2:1: trails: unknown key 'trails'; did you mean 'trials'?", 0), 0u)
      << typo[0];
  const std::vector<std::string> no_samples =
      SpecErrors("base: base.yaml\ndesign: random\naxes:\n  wall.yaw_deg: [0]\n");
  ASSERT_EQ(no_samples.size(), 1u);
  EXPECT_NE(no_samples[0].find("sweep.yaml:2:9: design.samples: random needs samples"),
            std::string::npos)
      << no_samples[0];
  const std::vector<std::string> no_base = SpecErrors("base: nowhere.yaml\naxes:\n  a: [1]\n");
  ASSERT_EQ(no_base.size(), 1u);
  EXPECT_EQ(no_base[0].rfind("sweep.yaml:1:7: base: no such scenario file or folder", 0), 0u)
      << no_base[0];
  EXPECT_EQ(SpecErrors("base: base.yaml\naxes:\n  wall.friction: {from: 0, to: 1, steps: 3, "
                       "log: true}\n"),
            std::vector<std::string>{
                "sweep.yaml:3:18: axes.wall.friction: a log range needs from > 0 and to > 0"});
}

TEST_F(SweepFileTest, AnAxisProblemIsReportedAtItsValueInTheSweepFile) {
  // an unknown key: once, at the axis key, with the scenario's own message
  const std::vector<std::string> unknown =
      PointErrors(Load("base: base.yaml\naxes:\n  wall.yaw_dge: [0, 5]\n"));
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown[0].rfind("sweep.yaml:3:3: wall.yaw_dge: unknown key", 0), 0u) << unknown[0];
  EXPECT_NE(unknown[0].find("yaw_deg"), std::string::npos) << "no did-you-mean: " << unknown[0];
  // a value the checks refuse: only that value, at its own position
  const std::vector<std::string> negative =
      PointErrors(Load("base: base.yaml\naxes:\n  wall.friction: [0.5, -1]\n"));
  ASSERT_EQ(negative.size(), 1u);
  EXPECT_EQ(negative[0].rfind("sweep.yaml:3:24: wall.friction: ", 0), 0u) << negative[0];
  EXPECT_NE(negative[0].find("(at wall.friction=-1)"), std::string::npos) << negative[0];
  // a value of the wrong type
  const std::vector<std::string> type =
      PointErrors(Load("base: base.yaml\naxes:\n  mission.trajectory.speed_mps: [fast]\n"));
  ASSERT_EQ(type.size(), 1u);
  EXPECT_EQ(type[0].rfind("sweep.yaml:3:34: mission.trajectory.speed_mps: ", 0), 0u) << type[0];
  // and good axes load the base with the values set
  const SweepSpec good = Load("base: base.yaml\naxes:\n  wall.yaw_deg: [0, 12.5]\n");
  const Scenario at = LoadSweepPoint(good, good.base, ExpandSweep(good)[1]);
  EXPECT_DOUBLE_EQ(at.wall.yaw_deg, 12.5);
  EXPECT_EQ(at.seed, 5);
}

}  // namespace
}  // namespace tacsim
