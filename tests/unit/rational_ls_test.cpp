// rational-ls, the least-squares rational fit (alta::rational).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "alta/error.h"
#include "alta/fit/least_squares.h"
#include "alta/io/alta_data_reader.h"
#include "alta/stream/sink.h"
#include "rational_test_data.h"
#include "test_util.h"

namespace alta::fit {
namespace {

using namespace alta::rational;

RationalData kirby2() { return test::rational_data("Kirby2.dat"); }

// NIST StRD Kirby2's certified values: y = (b1 + b2 x + b3 x^2) / (1 + b4 x + b5 x^2).
constexpr double kKirby2[5] = {1.6745063063E+00, -1.3927397867E-01, 2.5961181191E-03,
                               -1.7241811870E-03, 2.1664802578E-05};
constexpr double kKirby2Rss = 3.9050739624E+00;

LeastSquaresOptions kirby2_options() {
  LeastSquaresOptions o;
  o.basis = Basis::kMonomial;
  o.numerator_terms = 3;
  o.denominator_terms = 3;
  return o;
}

void expect_nist_kirby2(const RationalFunction& raw) {
  const double got[5] = {raw.numerator(0)[0], raw.numerator(0)[1], raw.numerator(0)[2],
                         raw.denominator(0)[1], raw.denominator(0)[2]};
  EXPECT_DOUBLE_EQ(raw.denominator(0)[0], 1);
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(got[i], kKirby2[i], 1e-6 * std::abs(kKirby2[i])) << "b" << i + 1;
}

TEST(RationalLeastSquares, ReproducesNistKirby2) {
  const RationalData data = kirby2();
  ASSERT_EQ(data.count(), 151u);
  const LeastSquaresResult r = fit_least_squares(data, kirby2_options());
  EXPECT_TRUE(r.summary.converged) << r.summary.termination;
  EXPECT_NEAR(r.summary.rss, kKirby2Rss, 1e-8 * kKirby2Rss);
  EXPECT_DOUBLE_EQ(r.summary.l2, std::sqrt(r.summary.rss / 151));
  EXPECT_GT(r.summary.linf, 0);
  EXPECT_EQ(r.summary.samples, 151u);
  // The fit's polynomials are of t in [-1, 1]: NIST's are of the raw x.
  RationalFunction raw = r.function.rebased(Basis::kMonomial, {-1.0}, {1.0});
  raw.normalize();
  expect_nist_kirby2(raw);
}

TEST(RationalLeastSquares, ReproducesNistKirby2WithoutRescaling) {
  // Monomials of the raw x (9.65 to 371.3): the design spans some twenty
  // orders of magnitude, which the equilibrated solves must survive.
  LeastSquaresOptions o = kirby2_options();
  o.rescale_inputs = false;
  const LeastSquaresResult r = fit_least_squares(kirby2(), o);
  EXPECT_TRUE(r.summary.converged) << r.summary.termination;
  EXPECT_NEAR(r.summary.rss, kKirby2Rss, 1e-8 * kKirby2Rss);
  EXPECT_EQ(r.function.input_min()[0], -1);
  expect_nist_kirby2(r.function);
}

TEST(RationalLeastSquares, KirbyInEveryBasisIsTheSameOptimum) {
  for (Basis basis : all_bases()) {
    LeastSquaresOptions o = kirby2_options();
    o.basis = basis;
    const LeastSquaresResult r = fit_least_squares(kirby2(), o);
    EXPECT_NEAR(r.summary.rss, kKirby2Rss, 1e-8 * kKirby2Rss) << name(basis);
    RationalFunction raw = r.function.rebased(Basis::kMonomial, {-1.0}, {1.0});
    raw.normalize();
    expect_nist_kirby2(raw);
  }
}

using test::unknown_input;

// n points of a theta_h, theta_d, phi_d-like box.
std::vector<double> points_3d(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> p;
  for (std::size_t i = 0; i < n; ++i) {
    p.push_back(u(rng) * std::numbers::pi / 2);
    p.push_back(u(rng) * std::numbers::pi / 2);
    p.push_back(u(rng) * std::numbers::pi);
  }
  return p;
}

// A function on the box of `points` with random coefficients, its
// denominator 1 plus a perturbation small enough to keep it positive.
RationalFunction known_function(Basis basis, const std::vector<double>& points, int channels,
                                int np, int nq, unsigned seed) {
  stream::SampleBlock b(3, channels, false);
  const std::vector<double> zero(static_cast<std::size_t>(channels), 0.0);
  for (std::size_t i = 0; i < points.size(); i += 3) b.push_back(&points[i], zero.data());
  RationalFunction f =
      function_for_data(RationalData::from_samples(unknown_input(3, channels), b), basis, np, nq);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int c = 0; c < channels; ++c) {
    for (double& a : f.numerator(c)) a = u(rng);
    for (double& q : f.denominator(c)) q = 0.4 / nq * u(rng);
    f.denominator(c)[0] = 1;
  }
  return f;
}

RationalData sample(const RationalFunction& f, const std::vector<double>& points, double noise = 0,
                    unsigned seed = 5) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  stream::SampleBlock b(3, f.channels(), false);
  std::vector<double> y(static_cast<std::size_t>(f.channels()));
  for (std::size_t i = 0; i < points.size(); i += 3) {
    f.evaluate(&points[i], y.data());
    for (double& v : y) v += noise * n(rng);
    b.push_back(&points[i], y.data());
  }
  return RationalData::from_samples(unknown_input(3, f.channels()), b);
}

TEST(RationalLeastSquares, RecoversAKnownFunctionInEveryBasis) {
  const auto points = points_3d(3000, 1);
  for (Basis basis : all_bases()) {
    const RationalFunction truth = known_function(basis, points, 2, 20, 10, 2);
    const RationalData data = sample(truth, points);
    LeastSquaresOptions o;
    o.basis = basis;
    o.numerator_degree = 3;  // 20 terms
    o.denominator_terms = 10;
    const LeastSquaresResult r = fit_least_squares(data, o);
    EXPECT_TRUE(r.summary.converged) << r.summary.termination;
    EXPECT_LT(r.summary.l2, 1e-12) << name(basis);
    ASSERT_EQ(r.function.numerator_terms(), 20);
    EXPECT_EQ(r.function.input_min(), truth.input_min());
    for (int c = 0; c < 2; ++c) {
      for (int i = 0; i < 20; ++i)
        EXPECT_NEAR(r.function.numerator(c)[i], truth.numerator(c)[i], 1e-9)
            << name(basis) << " a" << i;
      for (int j = 0; j < 10; ++j)
        EXPECT_NEAR(r.function.denominator(c)[j], truth.denominator(c)[j], 1e-9)
            << name(basis) << " b" << j;
    }
  }
}

TEST(RationalLeastSquares, EndsAtTheTrueOptimumNotAtTheReweightingsFixedPoint) {
  const auto points = points_3d(4000, 3);
  const RationalFunction truth = known_function(Basis::kChebyshev, points, 1, 10, 4, 4);
  const RationalData data = sample(truth, points, 0.05);
  LeastSquaresOptions o;
  o.numerator_terms = 10;
  o.denominator_terms = 4;
  LeastSquaresOptions linear = o;
  linear.max_iterations = 0;
  const auto fixed_point = fit_least_squares(data, linear);
  const auto r = fit_least_squares(data, o);
  EXPECT_TRUE(r.summary.converged) << r.summary.termination;
  EXPECT_GT(r.summary.refinement_iterations, 0);
  EXPECT_LT(r.summary.rss, fixed_point.summary.rss);
  EXPECT_NEAR(fixed_point.summary.rss, fixed_point.summary.reweighted_rss,
              1e-12 * fixed_point.summary.rss);
  // No coefficient moved either way lowers the cost.
  for (int k = 0; k < 14; ++k)
    for (double h : {-1e-5, 1e-5}) {
      RationalFunction g = r.function;
      if (k < 10)
        g.numerator(0)[k] += h;
      else if (k > 10)
        g.denominator(0)[k - 10] += h;
      LeastSquaresOptions none = o;
      none.max_iterations = 0;
      const auto s = refine_least_squares(g, data, none);
      EXPECT_GE(s.rss, r.summary.rss * (1 - 1e-13)) << k << " " << h;
    }
  // Refining from a perturbed start comes back to the same optimum.
  RationalFunction start = r.function;
  for (double& a : start.numerator(0)) a *= 1.01;
  for (double& b : start.denominator(0)) b *= 2;  // b_0 too: normalized first
  const auto s = refine_least_squares(start, data, o);
  EXPECT_TRUE(s.converged) << s.termination;
  EXPECT_NEAR(s.rss, r.summary.rss, 1e-9 * r.summary.rss);
  EXPECT_EQ(start.denominator(0)[0], 1);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(start.numerator(0)[i], r.function.numerator(0)[i], 1e-6);
}

TEST(RationalLeastSquares, TheNumberOfThreadsDoesNotChangeABit) {
  const auto points = points_3d(5000, 6);
  const RationalFunction truth = known_function(Basis::kLegendre, points, 1, 20, 10, 7);
  const RationalData data = sample(truth, points, 1e-3);
  LeastSquaresOptions o;
  o.basis = Basis::kLegendre;
  o.numerator_terms = 20;
  o.denominator_terms = 10;
  o.threads = 1;
  const auto one = fit_least_squares(data, o);
  for (int threads : {2, 3, 8}) {
    o.threads = threads;
    const auto r = fit_least_squares(data, o);
    EXPECT_EQ(r.summary.rss, one.summary.rss) << threads;
    EXPECT_EQ(r.summary.iterations, one.summary.iterations);
    for (int i = 0; i < 20; ++i)
      EXPECT_EQ(r.function.numerator(0)[i], one.function.numerator(0)[i]);
    for (int j = 0; j < 10; ++j)
      EXPECT_EQ(r.function.denominator(0)[j], one.function.denominator(0)[j]);
  }
}

// Channel c of data, as data of its own.
RationalData one_channel(const RationalData& data, int c) {
  stream::SampleBlock b(data.dim_in(), 1, false);
  for (std::size_t k = 0; k < data.block_count(); ++k) {
    const stream::SampleView v = data.block(k);
    for (std::size_t i = 0; i < v.count; ++i) b.push_back(v.input(i), v.value(i) + c);
  }
  return RationalData::from_samples(unknown_input(data.dim_in(), 1), b);
}

// The channels are fitted side by side, each pass over the data serving all
// of them: what each gets is what it gets alone, bit for bit, in as many
// passes as the channel that needs the most, with either way of summing the
// Gram matrices (which agree to rounding).
TEST(RationalLeastSquares, ChannelsSharePassesAndGetWhatTheyGetAlone) {
  const auto points = points_3d(3000, 11);
  const RationalFunction truth = known_function(Basis::kChebyshev, points, 3, 20, 10, 12);
  const RationalData data = sample(truth, points, 1e-2);
  for (GramMethod method : {GramMethod::kProducts, GramMethod::kMoments}) {
    LeastSquaresOptions o;
    o.numerator_terms = 20;
    o.denominator_terms = 10;
    o.gram_method = method;
    const auto all = fit_least_squares(data, o);
    int most_passes = 0, iterations = 0;
    for (int c = 0; c < 3; ++c) {
      const auto alone = fit_least_squares(one_channel(data, c), o);
      most_passes = std::max(most_passes, alone.summary.passes);
      iterations += alone.summary.iterations;
      for (int i = 0; i < 20; ++i)
        EXPECT_EQ(all.function.numerator(c)[i], alone.function.numerator(0)[i]) << c;
      for (int j = 0; j < 10; ++j)
        EXPECT_EQ(all.function.denominator(c)[j], alone.function.denominator(0)[j]) << c;
    }
    EXPECT_EQ(all.summary.iterations, iterations);
    EXPECT_EQ(all.summary.passes, most_passes);  // each count has measure()'s pass
  }
  LeastSquaresOptions o;
  o.numerator_terms = 20;
  o.denominator_terms = 10;
  o.gram_method = GramMethod::kProducts;
  const auto products = fit_least_squares(data, o);
  o.gram_method = GramMethod::kMoments;
  const auto moments = fit_least_squares(data, o);
  EXPECT_NEAR(moments.summary.rss, products.summary.rss, 1e-9 * products.summary.rss);
}

TEST(RationalLeastSquares, CountsTheValuesWithinTheirIntervals) {
  const auto points = points_3d(500, 8);
  const RationalFunction truth = known_function(Basis::kChebyshev, points, 1, 10, 4, 9);
  RationalData data = sample(truth, points, 1e-3);
  data.make_intervals(1.0, IntervalWidth::kAbsolute);
  LeastSquaresOptions o;
  o.numerator_terms = 10;
  o.denominator_terms = 4;
  EXPECT_EQ(fit_least_squares(data, o).summary.within_intervals, 500u);
  data.make_intervals(0, IntervalWidth::kAbsolute);
  EXPECT_LT(fit_least_squares(data, o).summary.within_intervals, 10u);
}

TEST(RationalLeastSquares, RejectsBadOptionsAndData) {
  const RationalData data = kirby2();
  auto fails_with_usage = [&](auto change) {
    LeastSquaresOptions o = kirby2_options();
    change(o);
    EXPECT_THROW(fit_least_squares(data, o), UsageError);
  };
  fails_with_usage([](LeastSquaresOptions& o) { o.numerator_terms = 0; });
  fails_with_usage([](LeastSquaresOptions& o) { o.denominator_terms = 0; });
  fails_with_usage([](LeastSquaresOptions& o) { o.denominator_terms = -2; });
  fails_with_usage([](LeastSquaresOptions& o) { o.numerator_terms = 100000; });
  fails_with_usage([](LeastSquaresOptions& o) {
    o.numerator_terms = 0;
    o.numerator_degree = 100000;
  });
  fails_with_usage([](LeastSquaresOptions& o) { o.threads = 0; });
  fails_with_usage([](LeastSquaresOptions& o) { o.tolerance = 0; });
  fails_with_usage([](LeastSquaresOptions& o) { o.max_iterations = -1; });
  fails_with_usage([](LeastSquaresOptions& o) { o.reweighting_iterations = 0; });
  // A degree instead of a number of terms: 1-D degree 2 is 3 terms.
  LeastSquaresOptions by_degree;
  by_degree.basis = Basis::kMonomial;
  by_degree.numerator_degree = 2;
  by_degree.denominator_degree = 2;
  EXPECT_NO_THROW(by_degree.validate());
  EXPECT_EQ(by_degree.numerator_count(1), 3);
  EXPECT_EQ(by_degree.denominator_count(3), 10);
  EXPECT_NEAR(fit_least_squares(data, by_degree).summary.rss, kKirby2Rss, 1e-8 * kKirby2Rss);

  // More unknowns than samples.
  LeastSquaresOptions big = kirby2_options();
  big.numerator_terms = 100;
  big.denominator_terms = 60;
  EXPECT_THROW(fit_least_squares(data, big), DataError);
  // A function of other dimensions.
  RationalFunction f(Basis::kMonomial, 2, 1, 3, 3, {0, 0}, {1, 1});
  EXPECT_THROW(refine_least_squares(f, data, kirby2_options()), DataError);
  // Intervals upside down never reach the fitter.
  stream::SampleBlock b(1, 1, true);
  const double x = 1, y = 1, lo = 2, up = 0;
  b.push_back(&x, &y, &lo, &up);
  stream::Header h = unknown_input(1, 1);
  h.confidence = stream::Confidence::kAsymmetric;
  EXPECT_THROW(RationalData::from_samples(h, b), DataError);
}

// Every rational with nq denominator terms includes the polynomials of np
// terms (q = 1), so its least-squares fit is at least as good as theirs. A
// reweighted start with a pole between the samples used to end worse (the
// gold-metallic-paint slice at np = nq = 20: L2 0.96 against 0.095 at
// np = nq = 10); the refinement now also starts from the polynomial fit.
TEST(RationalLeastSquares, NoWorseThanThePolynomialOfItsNumerator) {
  const RationalData data = test::rational_data("gold-metallic-paint.alta");
  for (int np : {10, 20, 40}) {
    LeastSquaresOptions o;
    o.numerator_terms = np;
    o.denominator_terms = 1;
    const double polynomial = fit_least_squares(data, o).summary.rss;
    o.denominator_terms = 20;
    const double rational = fit_least_squares(data, o).summary.rss;
    EXPECT_LE(rational, polynomial * (1 + 1e-9)) << "np " << np;
    std::printf("[ figures  ] gold-metallic-paint slice, np %d: RSS %g (nq 1), %g (nq 20)\n", np,
                polynomial, rational);
  }
}

// 1-D data from a function with a pole inside the samples' range, y =
// 1 / (x - 0.3) + 0.01 sin(7 x): the least-squares rational follows it, pole
// and all, unless the denominator is kept to one sign at the samples.
RationalData pole_data() {
  stream::SampleBlock b(1, 1, false);
  for (int i = 0; i < 200; ++i) {
    const double x = -1 + 2 * (i + 0.5) / 200, y = 1 / (x - 0.3) + 0.01 * std::sin(7 * x);
    b.push_back(&x, &y);
  }
  return RationalData::from_samples(unknown_input(1, 1), b);
}

// Samples where f's denominator is <= 0 and > 0, from evaluate_parts.
std::pair<int, int> denominator_signs(const RationalFunction& f, const RationalData& data) {
  std::pair<int, int> signs{0, 0};
  for (std::size_t k = 0; k < data.block_count(); ++k) {
    const stream::SampleView v = data.block(k);
    for (std::size_t i = 0; i < v.count; ++i) {
      double p, q;
      f.evaluate_parts(v.input(i), &p, &q);
      ++(q > 0 ? signs.second : signs.first);
    }
  }
  return signs;
}

TEST(RationalLeastSquares, KeepsTheDenominatorsSignAtTheSamplesUnlessAllowedPoles) {
  const RationalData data = pole_data();
  LeastSquaresOptions o;
  o.numerator_terms = 3;
  o.denominator_terms = 3;
  LeastSquaresOptions allow = o;
  allow.keep_denominator_sign = false;
  const auto poles = fit_least_squares(data, allow);
  const auto [poles_neg, poles_pos] = denominator_signs(poles.function, data);
  EXPECT_GT(std::min(poles_neg, poles_pos), 0);
  EXPECT_EQ(poles.summary.denominator_sign_changes,
            static_cast<std::uint64_t>(std::min(poles_neg, poles_pos)));
  EXPECT_LT(poles.summary.l2, 0.02);  // it follows the pole

  const auto kept = fit_least_squares(data, o);
  const auto [kept_neg, kept_pos] = denominator_signs(kept.function, data);
  EXPECT_EQ(std::min(kept_neg, kept_pos), 0);
  EXPECT_EQ(kept.summary.denominator_sign_changes, 0u);
  EXPECT_NE(kept.summary.termination.find("refined again keeping q's sign"), std::string::npos)
      << kept.summary.termination;
  // The polynomial of the same numerator is one of its candidates.
  LeastSquaresOptions polynomial = o;
  polynomial.denominator_terms = 1;
  EXPECT_LE(kept.summary.rss, fit_least_squares(data, polynomial).summary.rss * (1 + 1e-12));
  EXPECT_GT(kept.summary.rss, poles.summary.rss);

  // From a start with poles, the refinement does not add to them: perturbed
  // so that it has steps to take.
  RationalFunction start = poles.function;
  start.numerator(0)[0] *= 1.1;
  const auto before = denominator_signs(start, data);
  const auto s = refine_least_squares(start, data, o);
  const auto after = denominator_signs(start, data);
  EXPECT_GT(s.refinement_iterations, 0);
  EXPECT_LE(std::min(after.first, after.second), std::min(before.first, before.second));
}

}  // namespace
}  // namespace alta::fit
