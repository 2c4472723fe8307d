// The causal running median: spikes removed, zero-filled start, sums of pulses kept.

#include "estimator/median_filter.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace tacsim::estimator {
namespace {

std::vector<int64_t> FilterAll(MedianFilter<int64_t>* filter, const std::vector<int64_t>& in) {
  std::vector<int64_t> out;
  for (int64_t v : in) out.push_back(filter->Push(v));
  return out;
}

TEST(MedianFilterTest, WindowOneIsThePassThrough) {
  MedianFilter<int64_t> f(1);
  const std::vector<int64_t> in{3, -7, 500, 0, 2};
  EXPECT_EQ(FilterAll(&f, in), in) << "window-1 median output";
  EXPECT_EQ(f.delay_samples(), 0) << "window-1 delay";
}

TEST(MedianFilterTest, WindowThreeKillsASingleSpike) {
  MedianFilter<int64_t> f(3);
  // steady 10 counts per sample with one 500-count spike
  const std::vector<int64_t> out = FilterAll(&f, {10, 10, 10, 500, 10, 10, 10});
  // hand: history starts {0, 0}: med(0,0,10)=0, med(0,10,10)=10, then 10 throughout
  const std::vector<int64_t> expected{0, 10, 10, 10, 10, 10, 10};
  EXPECT_EQ(out, expected) << "median-3 output around a 500-count spike";
}

TEST(MedianFilterTest, WindowThreeKillsANegativeSpikeAtRest) {
  MedianFilter<int64_t> f(3);
  const std::vector<int64_t> out = FilterAll(&f, {0, 0, -300, 0, 0});
  EXPECT_EQ(out, (std::vector<int64_t>{0, 0, 0, 0, 0})) << "median-3 output of an isolated -300";
}

TEST(MedianFilterTest, WindowFiveKillsTwoAdjacentSpikes) {
  MedianFilter<int64_t> f(5);
  const std::vector<int64_t> out = FilterAll(&f, {4, 4, 4, 4, 4, 90, 90, 4, 4, 4});
  // after the warm-up (2 samples of zeros) every output is 4
  for (size_t i = 2; i < out.size(); ++i) EXPECT_EQ(out[i], 4) << "median-5 output " << i;
}

TEST(MedianFilterTest, MonotoneInputComesOutDelayedByHalfTheWindow) {
  MedianFilter<int64_t> f(5);
  EXPECT_EQ(f.delay_samples(), 2) << "median-5 delay";
  std::vector<int64_t> in;
  for (int i = 1; i <= 12; ++i) in.push_back(3 * i);
  const std::vector<int64_t> out = FilterAll(&f, in);
  // the centred median of a monotone sequence is its centre sample
  for (size_t i = 4; i < in.size(); ++i) {
    EXPECT_EQ(out[i], in[i - 2]) << "median-5 output " << i << " equals input " << i - 2;
  }
}

TEST(MedianFilterTest, ZeroFilledStartKeepsThePulseSum) {
  MedianFilter<int64_t> f(3);
  // five samples of 4 counts then rest: the output is the same pulse one sample later
  const std::vector<int64_t> out = FilterAll(&f, {4, 4, 4, 4, 4, 0, 0, 0});
  EXPECT_EQ(out, (std::vector<int64_t>{0, 4, 4, 4, 4, 4, 0, 0})) << "median-3 of a 5-sample pulse";
  int64_t sum = 0;
  for (int64_t v : out) sum += v;
  EXPECT_EQ(sum, 20) << "sum of the filtered pulse";
}

TEST(MedianFilterTest, CentreIsTheValueHalfAWindowBack) {
  MedianFilter<int64_t> f(5);
  f.Push(1);
  EXPECT_EQ(f.Centre(), 0) << "centre of {0, 0, 0, 0, 1} (zero fill)";
  f.Push(2);
  f.Push(3);
  EXPECT_EQ(f.Centre(), 1) << "centre of {0, 0, 1, 2, 3}";
  for (int64_t v : {4, 5, 6, 7}) f.Push(v);
  EXPECT_EQ(f.Centre(), 5) << "centre of {3, 4, 5, 6, 7} after the ring wrapped";
  MedianFilter<int64_t> one(1);
  one.Push(9);
  EXPECT_EQ(one.Centre(), 9) << "centre of a window of 1";
}

TEST(MedianFilterTest, ResetClampsAndRefills) {
  MedianFilter<int64_t> f(3);
  f.Reset(20, 0);
  EXPECT_EQ(f.window(), kMaxMedianWindow) << "window clamped to the maximum";
  f.Reset(0, 0);
  EXPECT_EQ(f.window(), 1) << "window clamped to 1";
  f.Reset(3, 7);
  EXPECT_EQ(f.Push(0), 7) << "median of {7, 7, 0} after a fill of 7";
}

TEST(MedianFilterTest, EvenWindowGivesTheLowerMiddle) {
  MedianFilter<double> f(4);
  f.Push(1.0);
  f.Push(2.0);
  f.Push(3.0);
  EXPECT_DOUBLE_EQ(f.Push(4.0), 2.0) << "median-4 of {1, 2, 3, 4}";
}

}  // namespace
}  // namespace tacsim::estimator
