// Seeded random streams: determinism per (seed, stream), independence, and sample statistics.

#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace tacsim {
namespace {

TEST(RandomStreamTest, SameSeedAndStreamGiveTheSameSequence) {
  RandomStream a(42, StreamId::kTrackball);
  RandomStream b(42, StreamId::kTrackball);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.Uniform(), b.Uniform()) << "uniform draw " << i;
    ASSERT_EQ(a.Normal(), b.Normal()) << "normal draw " << i;
  }
}

TEST(RandomStreamTest, EnumAndIntegerStreamIdsAgree) {
  RandomStream a(7, StreamId::kEeImu);
  RandomStream b(7, static_cast<uint64_t>(6));
  for (int i = 0; i < 10; ++i) ASSERT_EQ(a.Uniform(), b.Uniform()) << "draw " << i;
}

TEST(RandomStreamTest, SeedsAndStreamsDiffer) {
  RandomStream base(1, StreamId::kTrackball);
  RandomStream other_seed(2, StreamId::kTrackball);
  RandomStream other_stream(1, StreamId::kRotaryEncoder);
  int same_seed = 0, same_stream = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = base.Uniform();
    same_seed += x == other_seed.Uniform() ? 1 : 0;
    same_stream += x == other_stream.Uniform() ? 1 : 0;
  }
  EXPECT_EQ(same_seed, 0) << "draws shared by seeds 1 and 2";
  EXPECT_EQ(same_stream, 0) << "draws shared by two streams of one seed";
}

TEST(RandomStreamTest, UniformStatistics) {
  RandomStream rng(3, StreamId::kMocapBody);
  constexpr int kN = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0) << "uniform lower bound";
    ASSERT_LT(u, 1.0) << "uniform upper bound";
    sum += u;
    sum_sq += u * u;
  }
  const double mean = sum / kN;
  // mean 1/2 (sd of the mean 6.5e-4), variance 1/12
  EXPECT_NEAR(mean, 0.5, 0.003) << "uniform mean";
  EXPECT_NEAR(sum_sq / kN - mean * mean, 1.0 / 12.0, 0.002) << "uniform variance";
  for (int i = 0; i < 1000; ++i) {
    const double v = rng.Uniform(-2.0, 3.0);
    ASSERT_GE(v, -2.0) << "Uniform(-2, 3) lower bound";
    ASSERT_LT(v, 3.0) << "Uniform(-2, 3) upper bound";
  }
}

TEST(RandomStreamTest, NormalStatistics) {
  RandomStream rng(11, StreamId::kBodyImu);
  constexpr int kN = 200000;
  double sum = 0.0, sum_sq = 0.0, sum_4 = 0.0;
  int beyond_2_sigma = 0;
  for (int i = 0; i < kN; ++i) {
    const double x = rng.Normal();
    ASSERT_TRUE(std::isfinite(x)) << "normal draw " << i;
    sum += x;
    sum_sq += x * x;
    sum_4 += x * x * x * x;
    beyond_2_sigma += std::abs(x) > 2.0 ? 1 : 0;
  }
  const double mean = sum / kN;
  const double var = sum_sq / kN - mean * mean;
  // sd of the mean 2.2e-3, of the variance 3.2e-3; bounds are ~5 sd
  EXPECT_NEAR(mean, 0.0, 0.011) << "normal mean";
  EXPECT_NEAR(var, 1.0, 0.016) << "normal variance";
  EXPECT_NEAR(sum_4 / kN, 3.0, 0.08) << "normal fourth moment (kurtosis 3)";
  // P(|x| > 2) = 0.0455
  EXPECT_NEAR(static_cast<double>(beyond_2_sigma) / kN, 0.0455, 0.0025) << "normal tail mass";

  RandomStream scaled(11, StreamId::kBodyImu);
  RandomStream unit(11, StreamId::kBodyImu);
  for (int i = 0; i < 10; ++i) {
    ASSERT_DOUBLE_EQ(scaled.Normal(0.25), 0.25 * unit.Normal()) << "Normal(sigma) = sigma Normal()";
  }
}

TEST(RandomStreamTest, BernoulliRate) {
  RandomStream rng(5, static_cast<uint64_t>(StreamId::kFaultBase) + 2);
  constexpr int kN = 100000;
  int hits = 0;
  for (int i = 0; i < kN; ++i) hits += rng.Bernoulli(0.05) ? 1 : 0;
  // sd of the rate 6.9e-4
  EXPECT_NEAR(static_cast<double>(hits) / kN, 0.05, 0.0035) << "Bernoulli(0.05) rate";
  EXPECT_FALSE(rng.Bernoulli(0.0)) << "Bernoulli(0)";
  EXPECT_TRUE(rng.Bernoulli(1.0)) << "Bernoulli(1)";
}

}  // namespace
}  // namespace tacsim
