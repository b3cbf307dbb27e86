// Fits weighted by the samples' confidence intervals (FitOptions::weights
// intervals): the cost is each residual over its interval's half-width in
// the metric's error, summed; with intervals of +- one standard deviation
// of the noise, chi^2 / (n - p) is 1, the reported standard errors match
// the spread of the fitted parameters over noisy draws, and that spread is
// smaller than an unweighted fit's; data without intervals, or with an
// interval of no width, is refused with a message that says which.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/fit/fit_data.h"
#include "alta/fit/fitter.h"
#include "alta/fit/request.h"
#include "alta/model/model.h"
#include "fit_test_util.h"

namespace alta::fit {
namespace {

// The noise's standard deviation at a clean value y: a floor plus a part
// proportional to y, as a detector's shot noise grows with the signal, so
// that the samples near the lobe's peak are ten times as uncertain as the
// darkest.
double noise_sigma(double y) { return 0.004 + 0.05 * y; }

struct Interval {
  double lower, upper;
};

// clean's samples with the given values and intervals, one channel.
FitData with_intervals(const FitData& clean, const std::vector<double>& values,
                       const std::vector<Interval>& intervals) {
  stream::Header h = clean.header();
  h.confidence = stream::Confidence::kAsymmetric;
  stream::SampleBlock b(6, 1, true);
  for (std::size_t s = 0; s < clean.count(); ++s)
    b.push_back(clean.direction(s), &values[s], &intervals[s].lower, &intervals[s].upper);
  return FitData::from_samples(h, b, FitData::Measures::kSkip, FitData::Intervals::kKeep);
}

// One noisy draw of clean: each value plus Gaussian noise of noise_sigma,
// its interval the value +- that sigma.
FitData noisy_draw(const FitData& clean, std::mt19937& rng) {
  std::normal_distribution<double> unit(0, 1);
  std::vector<double> y(clean.count());
  std::vector<Interval> in(clean.count());
  for (std::size_t s = 0; s < clean.count(); ++s) {
    const double sigma = noise_sigma(clean.value(s)[0]);
    y[s] = clean.value(s)[0] + sigma * unit(rng);
    in[s] = {y[s] - sigma, y[s] + sigma};
  }
  return with_intervals(clean, y, in);
}

double deviation(const std::vector<double>& v) {
  double mean = 0;
  for (double x : v) mean += x / static_cast<double>(v.size());
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean);
  return std::sqrt(var / static_cast<double>(v.size() - 1));
}

// Lambert + Beckmann (kd 0.1, ks 0.5, alpha 0.2) at 400 direction pairs,
// drawn 400 times with noise whose deviation grows with the value. Weighted
// by the intervals, the fit is chi^2 with the true sigmas: chi^2 / (n - p)
// averages 1 (to 1%; one draw's has a deviation of sqrt(2 / 397) = 0.07),
// the reported standard errors (s^2 (J^T J)^-1, s^2 = chi^2 / (n - p))
// match the spread over the draws within 12% (the spread of 400 draws is
// known to 3.5%), and no parameter spreads more than the unweighted fit's
// (Gauss-Markov: the weighted fit is the efficient one; 5% for the
// sampling error): the roughness, which the lobe's noisy flanks decide,
// spreads about half as much (0.54), the diffuse term 0.85, ks 0.99.
TEST(FitWeights, StandardErrorsOfAFitWeightedByIntervalsMatchTheSpread) {
  const auto clean = test::synthetic(test::lambert_beckmann({0.1}, {0.5}, {0.2}), 400, 11);
  std::mt19937 rng(5);
  constexpr int kDraws = 400;
  std::vector<std::vector<double>> weighted(3), plain(3), reported(3);
  double chi2_per_dof = 0;
  FitOptions by_intervals;
  by_intervals.threads = 1;
  by_intervals.global = false;  // every draw from the same start
  by_intervals.weights = SampleWeights::kIntervals;
  FitOptions unweighted = by_intervals;
  unweighted.weights = SampleWeights::kMetric;
  for (int draw = 0; draw < kDraws; ++draw) {
    const auto data = noisy_draw(clean, rng);
    auto m = model::Model::parse("lambert + beckmann", 1);
    const auto s = fit(m, data, by_intervals);
    ASSERT_TRUE(s.converged) << s.termination;
    EXPECT_EQ(s.weights, "intervals");
    chi2_per_dof += s.final_cost / (400 - 3) / kDraws;
    EXPECT_NEAR(s.final_cost / (400 - 3), 1, 0.35);
    std::vector<double> x(3);
    m.get_free(x.data());
    for (std::size_t k = 0; k < 3; ++k) {
      weighted[k].push_back(x[k]);
      reported[k].push_back(s.standard_errors[k]);
    }
    auto u = model::Model::parse("lambert + beckmann", 1);
    EXPECT_EQ(fit(u, data, unweighted).weights, "");
    u.get_free(x.data());
    for (std::size_t k = 0; k < 3; ++k) plain[k].push_back(x[k]);
  }
  EXPECT_NEAR(chi2_per_dof, 1, 0.01);
  for (std::size_t k = 0; k < 3; ++k) {
    double se = 0;
    for (double r : reported[k]) se += r / kDraws;
    const double spread = deviation(weighted[k]);
    EXPECT_NEAR(se / spread, 1, 0.12)
        << "parameter " << k << ": reported " << se << ", spread over draws " << spread;
    EXPECT_LT(spread, (k == 2 ? 0.7 : 1.05) * deviation(plain[k]))
        << "parameter " << k << ": weighted " << spread << ", unweighted " << deviation(plain[k]);
  }
}

// The cost of a weighted fit at its start, under l2 and under Low's E2 (a
// log error, cos theta_i inside), against the sum written out: each
// residual over its asymmetric interval's half-width carried into the
// metric's error by hand.
TEST(FitWeights, CostIsEachResidualOverItsIntervalsHalfWidthInTheMetricsError) {
  const auto clean = test::synthetic(test::lambert_beckmann({0.1}, {0.5}, {0.2}), 300, 7);
  std::vector<double> y(clean.count());
  std::vector<Interval> in(clean.count());
  for (std::size_t s = 0; s < clean.count(); ++s) {
    y[s] = clean.value(s)[0] * (1 + 0.01 * std::sin(static_cast<double>(s)));
    in[s] = {y[s] - 0.01 - 0.02 * y[s], y[s] + 0.03 + 0.1 * y[s]};  // wider above
  }
  const auto data = with_intervals(clean, y, in);
  const auto start = test::lambert_beckmann({0.2}, {0.3}, {0.3});
  for (const Metric metric : {Metric::kL2, Metric::kLow2012E2}) {
    double want = 0;
    for (std::size_t s = 0; s < data.count(); ++s) {
      const auto g = model::Geometry::from_cartesian(data.direction(s));
      double f;
      start.evaluate(g, &f);
      double e, sigma;
      if (metric == Metric::kL2) {
        e = f - y[s];
        sigma = (in[s].upper - in[s].lower) / 2;
      } else {
        const double k = g.cos_i;
        e = std::log(1 + f * k) - std::log(1 + y[s] * k);
        sigma = (std::log(1 + in[s].upper * k) - std::log(1 + in[s].lower * k)) / 2;
      }
      want += (e / sigma) * (e / sigma);
    }
    auto m = start;
    FitOptions o;
    o.metric = metric;
    o.weights = SampleWeights::kIntervals;
    o.global = false;
    o.max_iterations = 1;
    const auto summary = fit(m, data, o);
    EXPECT_NEAR(summary.initial_cost, want, 1e-11 * want) << name(metric);
  }
}

// A subsample (the global stage's) keeps every interval it takes, and a
// weighted fit through the global stage on a subsample recovers clean data.
TEST(FitWeights, TheGlobalStagesSubsampleKeepsTheIntervals) {
  const auto truth = test::lambert_beckmann({0.1}, {0.5}, {0.2});
  const auto clean = test::synthetic(truth, 900, 13);
  std::vector<double> y(clean.count());
  std::vector<Interval> in(clean.count());
  for (std::size_t s = 0; s < clean.count(); ++s) {
    y[s] = clean.value(s)[0];
    in[s] = {y[s] - noise_sigma(y[s]), y[s] + 2 * noise_sigma(y[s])};
  }
  const auto data = with_intervals(clean, y, in);
  const auto part = data.subsample(300);
  ASSERT_TRUE(part.has_intervals());
  ASSERT_EQ(part.count(), 300u);
  for (std::size_t s = 0; s < part.count(); ++s) {
    EXPECT_EQ(part.lower(s)[0], in[3 * s].lower);
    EXPECT_EQ(part.upper(s)[0], in[3 * s].upper);
  }
  auto m = model::Model::parse("lambert + beckmann", 1);
  FitOptions o;
  o.weights = SampleWeights::kIntervals;
  o.global_samples = 300;
  fit(m, data, o);
  EXPECT_NEAR(m.parameter("beckmann.alpha").values[0], 0.2, 1e-8);
  EXPECT_NEAR(m.parameter("lambert.kd").values[0], 0.1, 1e-8);
}

std::string data_error(const FitData& data, const FitOptions& o) {
  auto m = model::Model::parse("lambert + beckmann", 1);
  try {
    fit(m, data, o);
  } catch (const DataError& e) {
    return e.what();
  }
  return "fitted";
}

TEST(FitWeights, DataWithoutIntervalsOrWithAPointIntervalIsRefused) {
  const auto clean = test::synthetic(test::lambert_beckmann({0.1}, {0.5}, {0.2}), 50, 3);
  FitOptions o;
  o.weights = SampleWeights::kIntervals;
  EXPECT_NE(data_error(clean, o).find("the data has no confidence intervals to weigh its "
                                      "samples by (weights intervals)"),
            std::string::npos)
      << data_error(clean, o);
  std::vector<double> y(clean.count());
  std::vector<Interval> in(clean.count());
  for (std::size_t s = 0; s < clean.count(); ++s) {
    y[s] = clean.value(s)[0];
    in[s] = {y[s] - 0.01, y[s] + 0.01};
  }
  in[6] = {y[6], y[6]};
  const auto point = with_intervals(clean, y, in);
  EXPECT_NE(data_error(point, o).find("sample 7, channel 1: its interval ["), std::string::npos)
      << data_error(point, o);
  EXPECT_NE(data_error(point, o).find("has no width"), std::string::npos) << data_error(point, o);
  // Dropped when not asked for: the same data fits by the metric alone.
  o.weights = SampleWeights::kMetric;
  EXPECT_EQ(data_error(point, o), "fitted");
  // A log error undefined at a lower bound (1 + f cos_i <= 0).
  in[6] = {-2000, y[6] + 0.01};
  o.weights = SampleWeights::kIntervals;
  o.metric = Metric::kLog;
  EXPECT_NE(data_error(with_intervals(clean, y, in), o)
                .find("reaches where the log metric's error is not defined"),
            std::string::npos)
      << data_error(with_intervals(clean, y, in), o);
}

TEST(FitWeights, RequestsNameTheWeights) {
  using test::refusal;
  FitRequest r;
  r.model = "lambert";
  r.weights = "intervals";
  EXPECT_EQ(refusal(r), "accepted");
  r.weights = "Metric";
  EXPECT_EQ(refusal(r), "accepted");
  EXPECT_EQ(parse_weights("INTERVALS"), SampleWeights::kIntervals);
  r.weights = "sigma";
  EXPECT_NE(refusal(r).find("unknown weights 'sigma'; known: metric"), std::string::npos)
      << refusal(r);
  FitRequest q;
  q.fitter = "rational-qp";
  q.weights = "intervals";
  EXPECT_NE(refusal(q).find("weights applies to the analytic fitters"), std::string::npos)
      << refusal(q);
}

}  // namespace
}  // namespace alta::fit
