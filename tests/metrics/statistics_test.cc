// Percentiles (numpy's linear method), box-plot outliers and the sample statistics, checked
// against values computed by hand.

#include "metrics/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tacsim::metrics {
namespace {

TEST(StatisticsTest, PercentileInterpolatesBetweenClosestRanks) {
  // numpy.percentile([1, 2, 3, 4], 25) = 1.75; of 1..10 at 10 % = 1.9, at 90 % = 9.1
  EXPECT_DOUBLE_EQ(Percentile({4, 1, 3, 2}, 25), 1.75) << "p25 of 1..4";
  std::vector<double> ten;
  for (int i = 1; i <= 10; ++i) ten.push_back(i);
  EXPECT_DOUBLE_EQ(Percentile(ten, 10), 1.9) << "p10 of 1..10";
  EXPECT_DOUBLE_EQ(Percentile(ten, 50), 5.5) << "median of 1..10";
  EXPECT_DOUBLE_EQ(Percentile(ten, 90), 9.1) << "p90 of 1..10";
  EXPECT_DOUBLE_EQ(Percentile({7}, 90), 7.0) << "percentile of one value";
  EXPECT_TRUE(std::isnan(Percentile({}, 50))) << "percentile of nothing";
}

TEST(StatisticsTest, BoxStatsCountsTukeyOutliersOnBothSides) {
  // 1, 2, 3, 4, 100: p25 = 2, p75 = 4, IQR 2, fences -1 and 7 -> 100 is the one outlier
  const BoxStats b = ComputeBoxStats({3, 100, 1, 4, 2});
  EXPECT_EQ(b.count, 5);
  EXPECT_DOUBLE_EQ(b.p25, 2.0) << "p25";
  EXPECT_DOUBLE_EQ(b.p50, 3.0) << "p50";
  EXPECT_DOUBLE_EQ(b.p75, 4.0) << "p75";
  EXPECT_EQ(b.outliers, 1) << "outliers";
  EXPECT_EQ(b.outliers_high, 1) << "outliers above";
  const BoxStats low = ComputeBoxStats({-100, 1, 2, 3, 4});
  EXPECT_EQ(low.outliers_low, 1) << "outliers below";
  EXPECT_EQ(ComputeBoxStats({}).count, 0) << "empty sample";
}

TEST(StatisticsTest, StatsUseTheSampleStandardDeviation) {
  // mean 2.5, sample variance of 1, 2, 3, 4 = 5/3
  const Stats s = ComputeStats({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_NEAR(s.std, std::sqrt(5.0 / 3.0), 1e-15) << "sample std (n - 1)";
  EXPECT_EQ(ComputeStats({3}).std, 0.0) << "std of one value";
}

}  // namespace
}  // namespace tacsim::metrics
