// Tests of stats::Residuals, the one error measurement of the fitters and
// alta-compare: figures worked out by hand, NaN and intervals, and the
// property the fitters rely on: measuring block by block in parallel and
// merging the blocks in order gives the very bits of measuring every sample
// in turn.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "alta/error.h"
#include "alta/stats/residuals.h"
#include "alta/stream/samples.h"

namespace alta::stats {
namespace {

// value - reference per sample, two channels: (-0.5, 0), (1, -0.5), (0, -2).
// |e|^2 = 0.25, 1.25, 4: l2 = sqrt(5.5 / 3); linf = 2;
// channel 0: sqrt(1.25 / 3), channel 1: sqrt(4.25 / 3).
TEST(StatsResiduals, FiguresWorkedOutByHand) {
  Residuals r(2);
  const double ref[3][2] = {{1, 2}, {2, 0}, {4, -1}};
  const double val[3][2] = {{0.5, 2}, {3, -0.5}, {4, -3}};
  for (int i = 0; i < 3; ++i) r.add(val[i], ref[i]);
  EXPECT_EQ(r.samples(), 3u);
  EXPECT_EQ(r.channels(), 2);
  EXPECT_EQ(r.sum_of_squares(), 5.5);
  EXPECT_DOUBLE_EQ(r.l2(), std::sqrt(5.5 / 3));
  EXPECT_EQ(r.linf(), 2.0);
  EXPECT_DOUBLE_EQ(r.channel_rms(0), std::sqrt(1.25 / 3));
  EXPECT_DOUBLE_EQ(r.channel_rms(1), std::sqrt(4.25 / 3));
  EXPECT_EQ(r.intervals_checked(), 0u);
}

TEST(StatsResiduals, NoSampleGivesZeros) {
  const Residuals r(3);
  EXPECT_EQ(r.samples(), 0u);
  EXPECT_EQ(r.l2(), 0.0);
  EXPECT_EQ(r.linf(), 0.0);
  EXPECT_EQ(r.channel_rms(2), 0.0);
}

// Once a difference is NaN, Linf stays NaN whatever follows, so that no
// tolerance accepts it (std::max would drop it).
TEST(StatsResiduals, NanStaysInLinf) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Residuals r(1);
  const double one = 1, big = 100, zero = 0;
  r.add(&one, &zero);
  r.add(&nan, &zero);
  r.add(&big, &zero);
  EXPECT_TRUE(std::isnan(r.linf()));
  EXPECT_TRUE(std::isnan(r.l2()));
  Residuals part(1), merged(1);
  part.add(&nan, &zero);
  merged.merge(part);
  EXPECT_TRUE(std::isnan(merged.linf()));
}

// A value outside its interval counts once per channel; NaN is outside.
TEST(StatsResiduals, CountsValuesOutsideTheirIntervals) {
  Residuals r(2);
  const double ref[2] = {1, 1}, lower[2] = {0.5, 0.5}, upper[2] = {1.5, 1.5};
  const double inside[2] = {1.2, 0.5}, outside[2] = {1.6, 0.4};
  const double nan[2] = {std::numeric_limits<double>::quiet_NaN(), 1};
  r.add(inside, ref, lower, upper);
  r.add(outside, ref, lower, upper);
  r.add(nan, ref, lower, upper);
  r.add(inside, ref);  // no interval: not checked
  EXPECT_EQ(r.intervals_checked(), 6u);
  EXPECT_EQ(r.intervals_violated(), 3u);
  EXPECT_EQ(r.samples(), 4u);
}

// Samples over several blocks, one of them partial, with values whose
// squares do not add exactly: the blocks measured apart (as threads do)
// and merged in order give the same bits as one Residuals given every
// sample in turn.
TEST(StatsResiduals, BlocksMergedInOrderGiveTheBitsOfOnePass) {
  const std::size_t block = stream::kChunkSamples;
  const std::size_t n = 2 * block + 12345;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> val(3 * n), ref(3 * n);
  for (auto& v : val) v = u(rng);
  for (auto& v : ref) v = std::exp(3 * u(rng));
  Residuals one_pass(3);
  for (std::size_t i = 0; i < n; ++i) one_pass.add(&val[3 * i], &ref[3 * i]);
  Residuals merged(3);
  for (std::size_t b = 0; b * block < n; ++b) {
    Residuals part(3);
    for (std::size_t i = b * block; i < std::min(n, (b + 1) * block); ++i)
      part.add(&val[3 * i], &ref[3 * i]);
    merged.merge(part);
  }
  EXPECT_EQ(merged.samples(), n);
  EXPECT_EQ(merged.sum_of_squares(), one_pass.sum_of_squares());
  EXPECT_EQ(merged.l2(), one_pass.l2());
  EXPECT_EQ(merged.linf(), one_pass.linf());
  for (int c = 0; c < 3; ++c) EXPECT_EQ(merged.channel_rms(c), one_pass.channel_rms(c));
  // Both are the sum of squares to rounding.
  double plain = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double norm = 0;
    for (int c = 0; c < 3; ++c)
      norm += (val[3 * i + c] - ref[3 * i + c]) * (val[3 * i + c] - ref[3 * i + c]);
    plain += norm;
  }
  EXPECT_NEAR(plain, one_pass.sum_of_squares(), 1e-9 * plain);
}

// merge() takes one block after whole blocks; anything else is a bug in
// the caller, not a figure to report.
TEST(StatsResiduals, MergeRefusesWhatWouldChangeTheSums) {
  const double one = 1, zero = 0;
  Residuals partial(1), next(1);
  partial.add(&one, &zero);
  next.add(&one, &zero);
  Residuals merged(1);
  merged.merge(partial);
  EXPECT_THROW(merged.merge(next), Error);
  EXPECT_THROW(Residuals(2).merge(Residuals(1)), Error);
}

}  // namespace
}  // namespace alta::stats
