// Bases, rational functions and rational data (alta::rational).
#include "alta/rational/rational_function.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <random>
#include <vector>

#include "alta/error.h"
#include "alta/fit/rational_data.h"
#include "alta/rational/basis.h"
#include "alta/stream/reader.h"
#include "alta/stream/writer.h"
#include "test_util.h"

namespace alta::rational {
namespace {

using fit::function_for_data;
using fit::IntervalWidth;
using fit::RationalData;

// Points in [-1, 1], both ends included, and a few beyond, where the
// recurrences must still give the polynomials.
std::vector<double> test_points() {
  std::vector<double> t;
  for (int i = 0; i <= 200; ++i) t.push_back(-1 + i / 100.0);
  for (double x : {-2.5, -1.25, 1.0 + 1e-9, 1.7, 3.0}) t.push_back(x);
  return t;
}

TEST(RationalBasis, NamesRoundTrip) {
  for (Basis b : all_bases()) EXPECT_EQ(parse_basis(name(b)), b);
  EXPECT_EQ(parse_basis("Chebyshev"), Basis::kChebyshev);
  EXPECT_EQ(name(Basis::kLegendre), "legendre");
  try {
    parse_basis("hermite");
    FAIL() << "no exception";
  } catch (const UsageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'hermite'"), std::string::npos) << m;
    for (const char* choice : {"monomial", "legendre", "chebyshev"})
      EXPECT_NE(m.find(choice), std::string::npos) << m;
  }
}

TEST(RationalBasis, LegendreMatchesClosedForms) {
  const auto closed = [](int n, double x) {
    const double x2 = x * x;
    switch (n) {
      case 0:
        return 1.0;
      case 1:
        return x;
      case 2:
        return (3 * x2 - 1) / 2;
      case 3:
        return (5 * x2 - 3) * x / 2;
      case 4:
        return (35 * x2 * x2 - 30 * x2 + 3) / 8;
      default:
        return ((63 * x2 - 70) * x2 + 15) * x / 8;
    }
  };
  double v[6];
  for (double t : test_points()) {
    evaluate_1d(Basis::kLegendre, t, 5, v);
    for (int n = 0; n <= 5; ++n)
      EXPECT_NEAR(v[n], closed(n, t), 1e-14 * std::max(1.0, std::abs(closed(n, t))))
          << "P" << n << "(" << t << ")";
  }
}

TEST(RationalBasis, ChebyshevMatchesClosedForms) {
  const auto closed = [](int n, double x) {
    const double x2 = x * x;
    switch (n) {
      case 0:
        return 1.0;
      case 1:
        return x;
      case 2:
        return 2 * x2 - 1;
      case 3:
        return (4 * x2 - 3) * x;
      case 4:
        return 8 * x2 * x2 - 8 * x2 + 1;
      default:
        return ((16 * x2 - 20) * x2 + 5) * x;
    }
  };
  double v[6];
  for (double t : test_points()) {
    evaluate_1d(Basis::kChebyshev, t, 5, v);
    for (int n = 0; n <= 5; ++n) {
      EXPECT_NEAR(v[n], closed(n, t), 1e-14 * std::max(1.0, std::abs(closed(n, t))))
          << "T" << n << "(" << t << ")";
      if (std::abs(t) <= 1) {
        EXPECT_NEAR(v[n], std::cos(n * std::acos(t)), 1e-13);
      }
    }
  }
}

TEST(RationalBasis, MonomialsArePowers) {
  double v[8];
  for (double t : test_points()) {
    evaluate_1d(Basis::kMonomial, t, 7, v);
    for (int n = 0; n <= 7; ++n) EXPECT_DOUBLE_EQ(v[n], std::pow(t, n));
  }
  evaluate_1d(Basis::kLegendre, 0.3, 0, v);
  EXPECT_EQ(v[0], 1);
}

TEST(RationalBasis, MultiIndicesByDegreeThenDescendingLexicographic) {
  const BasisFunctions two(Basis::kMonomial, 2, 6);
  const std::vector<std::vector<int>> want2 = {{0, 0}, {1, 0}, {0, 1}, {2, 0}, {1, 1}, {0, 2}};
  for (int j = 0; j < 6; ++j) {
    const auto e = two.exponents(j);
    EXPECT_EQ(std::vector<int>(e.begin(), e.end()), want2[static_cast<std::size_t>(j)]) << j;
  }
  EXPECT_EQ(two.max_degree(), 2);

  const BasisFunctions three(Basis::kChebyshev, 3, 14);
  const std::vector<std::vector<int>> want3 = {
      {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 0}, {1, 1, 0}, {1, 0, 1},
      {0, 2, 0}, {0, 1, 1}, {0, 0, 2}, {3, 0, 0}, {2, 1, 0}, {2, 0, 1}, {1, 2, 0}};
  for (int j = 0; j < 14; ++j) {
    const auto e = three.exponents(j);
    EXPECT_EQ(std::vector<int>(e.begin(), e.end()), want3[static_cast<std::size_t>(j)]) << j;
  }
  EXPECT_EQ(three.degree(13), 3);
  EXPECT_EQ(three.max_degree(), 3);

  const BasisFunctions one(Basis::kLegendre, 1, 4);
  for (int j = 0; j < 4; ++j) EXPECT_EQ(one.exponents(j)[0], j);

  EXPECT_THROW(BasisFunctions(Basis::kMonomial, 0, 3), UsageError);
  EXPECT_THROW(BasisFunctions(Basis::kMonomial, 2, 0), UsageError);
}

TEST(RationalBasis, TermCountsOfADegree) {
  EXPECT_EQ(terms_for_degree(2, 2), 6u);
  EXPECT_EQ(terms_for_degree(3, 2), 10u);
  EXPECT_EQ(terms_for_degree(3, 7), 120u);
  EXPECT_EQ(terms_for_degree(1, 9), 10u);
  EXPECT_EQ(terms_for_degree(6, 0), 1u);
  EXPECT_EQ(degree_for_terms(3, 100), 7);
  EXPECT_EQ(degree_for_terms(3, 120), 7);
  EXPECT_EQ(degree_for_terms(3, 121), 8);
  EXPECT_EQ(degree_for_terms(2, 1), 0);
  // Every full degree ends where terms_for_degree says.
  const BasisFunctions f(Basis::kMonomial, 4, static_cast<int>(terms_for_degree(4, 5)) + 1);
  for (int degree = 0; degree <= 5; ++degree) {
    const int last = static_cast<int>(terms_for_degree(4, degree)) - 1;
    EXPECT_EQ(f.degree(last), degree);
    EXPECT_EQ(f.degree(last + 1), degree + 1);
  }
}

TEST(RationalBasis, TermsAreProductsOfTheOneDimensionalPolynomials) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Basis basis : all_bases()) {
    const BasisFunctions f(basis, 3, 120);
    std::vector<double> values(120), workspace(f.workspace_size());
    for (int trial = 0; trial < 50; ++trial) {
      const double t[3] = {u(rng), u(rng), u(rng)};
      f.evaluate(t, values.data(), workspace.data());
      double one_d[3][8];
      for (int k = 0; k < 3; ++k) evaluate_1d(basis, t[k], 7, one_d[k]);
      for (int j = 0; j < 120; ++j) {
        const auto e = f.exponents(j);
        const double want = one_d[0][e[0]] * one_d[1][e[1]] * one_d[2][e[2]];
        EXPECT_NEAR(values[static_cast<std::size_t>(j)], want,
                    1e-15 * std::max(1.0, std::abs(want)))
            << name(basis) << " term " << j;
      }
    }
  }
}

TEST(RationalFunction, EvaluatesTheRatioOnItsBox) {
  // One coordinate on [0, 2], so t = x - 1; two channels.
  RationalFunction f(Basis::kMonomial, 1, 2, 2, 3, {0.0}, {2.0});
  EXPECT_EQ(f.basis_functions().size(), 3);
  const std::vector<double> a0 = {1, 2}, b0 = {1, 0, 1};  // (1 + 2t) / (1 + t^2)
  const std::vector<double> a1 = {3, 0}, b1 = {2, 1, 0};  // 3 / (2 + t)
  std::copy(a0.begin(), a0.end(), f.numerator(0).begin());
  std::copy(b0.begin(), b0.end(), f.denominator(0).begin());
  std::copy(a1.begin(), a1.end(), f.numerator(1).begin());
  std::copy(b1.begin(), b1.end(), f.denominator(1).begin());
  for (double x : {0.0, 0.25, 1.0, 1.5, 2.0, 3.5}) {
    const double t = x - 1;
    double out[2];
    f.evaluate(&x, out);
    EXPECT_DOUBLE_EQ(out[0], (1 + 2 * t) / (1 + t * t)) << x;
    EXPECT_DOUBLE_EQ(out[1], 3 / (2 + t)) << x;
  }
  const double xs[3] = {0.0, 1.0, 2.0};
  double many[6];
  f.evaluate(xs, 3, many);
  EXPECT_DOUBLE_EQ(many[4], 1.5);  // sample 3, channel 1
  EXPECT_DOUBLE_EQ(many[5], 1.0);

  // A new function is 0 everywhere.
  const RationalFunction zero(Basis::kLegendre, 2, 1, 6, 3, {0, 0}, {1, 1});
  const double u[2] = {0.3, 0.9};
  double z;
  zero.evaluate(u, &z);
  EXPECT_EQ(z, 0);
}

TEST(RationalFunction, WhereTheDenominatorVanishesTheValueIsWhatDivisionGives) {
  // q = t on [-1, 1]: a pole at u = 0.
  RationalFunction f(Basis::kChebyshev, 1, 1, 1, 2, {-1.0}, {1.0});
  f.denominator(0)[0] = 0;
  f.denominator(0)[1] = 1;
  f.numerator(0)[0] = 1;
  double u = 0, out;
  f.evaluate(&u, &out);
  EXPECT_TRUE(std::isinf(out) && out > 0);
  f.numerator(0)[0] = 0;
  f.evaluate(&u, &out);
  EXPECT_TRUE(std::isnan(out));
  u = 0.5;
  f.evaluate(&u, &out);
  EXPECT_EQ(out, 0);
}

TEST(RationalFunction, RejectsWhatCannotBeAFunction) {
  EXPECT_THROW(RationalFunction(Basis::kMonomial, 1, 1, 0, 1, {0.0}, {1.0}), DataError);
  EXPECT_THROW(RationalFunction(Basis::kMonomial, 1, 1, 1, 0, {0.0}, {1.0}), DataError);
  EXPECT_THROW(RationalFunction(Basis::kMonomial, 1, 1, 1, 1, {1.0}, {1.0}), DataError);
  EXPECT_THROW(RationalFunction(Basis::kMonomial, 1, 1, 1, 1, {0.0}, {NAN}), DataError);
  EXPECT_THROW(RationalFunction(Basis::kMonomial, 2, 1, 1, 1, {0.0}, {1.0}), DataError);
  EXPECT_THROW(RationalFunction(Basis::kMonomial, 1, 0, 1, 1, {0.0}, {1.0}), DataError);
}

// A random function of 2 coordinates whose denominator stays near 1.
RationalFunction random_function(Basis basis, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  RationalFunction f(basis, 2, 2, 10, 6, {0.5, -3.0}, {2.0, 1.0});
  for (int c = 0; c < 2; ++c) {
    for (double& a : f.numerator(c)) a = u(rng);
    for (double& b : f.denominator(c)) b = 0.1 * u(rng);
    f.denominator(c)[0] = 1;
  }
  return f;
}

TEST(RationalFunction, RebasedIsTheSameFunction) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0.5, 2.0), y(-3.0, 1.0);
  for (Basis from : all_bases())
    for (Basis to : all_bases()) {
      const RationalFunction f = random_function(from, 11);
      const RationalFunction raw = f.rebased(to, {-1, -1}, {1, 1});
      const RationalFunction other = f.rebased(to, {0, -4}, {3, 2});
      EXPECT_EQ(raw.basis(), to);
      EXPECT_EQ(other.input_min()[1], -4);
      for (int i = 0; i < 100; ++i) {
        const double u[2] = {x(rng), y(rng)};
        double want[2], got[2], got2[2];
        f.evaluate(u, want);
        raw.evaluate(u, got);
        other.evaluate(u, got2);
        for (int c = 0; c < 2; ++c) {
          EXPECT_NEAR(got[c], want[c], 1e-11 * std::max(1.0, std::abs(want[c])))
              << name(from) << " -> " << name(to);
          EXPECT_NEAR(got2[c], want[c], 1e-11 * std::max(1.0, std::abs(want[c])));
        }
      }
    }
  // Into the monomials of the raw coordinate by hand: on [0, 2], t = u - 1,
  // so 1 + 2t + 3t^2 = 2 - 4u + 3u^2.
  RationalFunction g(Basis::kMonomial, 1, 1, 3, 1, {0.0}, {2.0});
  g.numerator(0)[0] = 1;
  g.numerator(0)[1] = 2;
  g.numerator(0)[2] = 3;
  g.denominator(0)[0] = 2;
  RationalFunction raw = g.rebased(Basis::kMonomial, {-1.0}, {1.0});
  EXPECT_NEAR(raw.numerator(0)[0], 2, 1e-15);
  EXPECT_NEAR(raw.numerator(0)[1], -4, 1e-15);
  EXPECT_NEAR(raw.numerator(0)[2], 3, 1e-15);
  raw.normalize();
  EXPECT_DOUBLE_EQ(raw.numerator(0)[1], -2);
  EXPECT_DOUBLE_EQ(raw.denominator(0)[0], 1);
}

stream::Header header_of(int dim_in, int dim_out, bool bounds) {
  stream::Header h;
  h.parametrization = param::Parametrization::kUnknownInput;
  h.dim_in = dim_in;
  h.dim_out = dim_out;
  h.confidence = bounds ? stream::Confidence::kAsymmetric : stream::Confidence::kNone;
  return h;
}

TEST(RationalFunction, ForDataTakesTheDataBox) {
  stream::SampleBlock b(2, 1, false);
  const double in[3][2] = {{1, 5}, {-2, 5}, {4, 5}};
  const double y = 1;
  for (const auto& u : in) b.push_back(u, &y);
  const auto data = RationalData::from_samples(header_of(2, 1, false), b);
  const auto f = function_for_data(data, Basis::kLegendre, 3, 2);
  EXPECT_EQ(f.input_min()[0], -2);
  EXPECT_EQ(f.input_max()[0], 4);
  // The second coordinate does not vary: a box of width 1 around it, t = 0.
  EXPECT_EQ(f.input_min()[1], 4.5);
  EXPECT_EQ(f.input_max()[1], 5.5);
  double t[2];
  f.to_unit_box(in[0], t);
  EXPECT_DOUBLE_EQ(t[0], 0);
  EXPECT_EQ(t[1], 0);
  EXPECT_THROW(function_for_data(RationalData{}, Basis::kLegendre, 1, 1), DataError);
}

TEST(RationalData, KeepsSamplesIntervalsAndTheirBox) {
  stream::SampleBlock b(1, 2, true);
  for (int i = 0; i < 70000; ++i) {  // more than one block
    const double x = i * 0.001, y[2] = {x, -x}, lo[2] = {x - 1, -x - 2}, up[2] = {x + 1, -x};
    b.push_back(&x, y, lo, up);
  }
  const auto d = RationalData::from_samples(header_of(1, 2, true), b);
  EXPECT_EQ(d.count(), 70000u);
  EXPECT_EQ(d.block_count(), 2u);
  EXPECT_EQ(d.block(1).count, 70000u - stream::kChunkSamples);
  EXPECT_TRUE(d.has_intervals());
  EXPECT_DOUBLE_EQ(*d.input(69999), 69.999);
  EXPECT_DOUBLE_EQ(d.value(66000)[1], -66.0);
  EXPECT_DOUBLE_EQ(d.lower(66000)[1], -68.0);
  EXPECT_DOUBLE_EQ(d.upper(66000)[0], 67.0);
  EXPECT_EQ(d.input_min()[0], 0);
  EXPECT_DOUBLE_EQ(d.input_max()[0], 69.999);
}

TEST(RationalData, IntervalsFromAHalfWidth) {
  stream::SampleBlock b(1, 1, false);
  for (double y : {2.0, -4.0, 0.0}) b.push_back(&y, &y);
  auto d = RationalData::from_samples(header_of(1, 1, false), b);
  EXPECT_FALSE(d.has_intervals());
  d.make_intervals(0.5, IntervalWidth::kAbsolute);
  EXPECT_TRUE(d.has_intervals());
  EXPECT_TRUE(d.header().has_bounds());
  EXPECT_EQ(*d.lower(0), 1.5);
  EXPECT_EQ(*d.upper(1), -3.5);
  d.make_intervals(0.25, IntervalWidth::kRelative);
  EXPECT_EQ(*d.lower(0), 1.5);
  EXPECT_EQ(*d.upper(0), 2.5);
  EXPECT_EQ(*d.lower(1), -5.0);
  EXPECT_EQ(*d.upper(1), -3.0);
  EXPECT_EQ(*d.lower(2), 0.0);
  EXPECT_EQ(*d.upper(2), 0.0);
  EXPECT_THROW(d.make_intervals(-1, IntervalWidth::kAbsolute), UsageError);
  EXPECT_THROW(d.make_intervals(NAN, IntervalWidth::kRelative), UsageError);
}

TEST(RationalData, RejectsBadSamples) {
  const double x = 1, y = 2;
  {
    stream::SampleBlock b(1, 1, true);
    const double lo = 3, up = 2;
    b.push_back(&x, &y, &lo, &up);
    try {
      RationalData::from_samples(header_of(1, 1, true), b);
      FAIL() << "lower > upper accepted";
    } catch (const DataError& e) {
      EXPECT_EQ(std::string(e.what()),
                "cannot fit the data: sample 1 (at 1): its lower bound in channel 1, 3, is above "
                "its upper bound, 2; the samples of a fit cannot hold a lower bound above its "
                "upper bound");
    }
  }
  for (double bad : {NAN, INFINITY, -INFINITY}) {
    stream::SampleBlock values(1, 1, false), inputs(1, 1, false), bounds(1, 1, true);
    values.push_back(&x, &y);
    values.push_back(&x, &bad);
    inputs.push_back(&bad, &y);
    const double lo = 0;
    bounds.push_back(&x, &y, &lo, &bad);
    EXPECT_THROW(RationalData::from_samples(header_of(1, 1, false), values), DataError);
    try {
      RationalData::from_samples(header_of(1, 1, false), values);
    } catch (const DataError& e) {  // the second sample: numbered across the data
      EXPECT_NE(std::string(e.what()).find("sample 2 (at 1): its value in channel 1 is "),
                std::string::npos)
          << e.what();
    }
    EXPECT_THROW(RationalData::from_samples(header_of(1, 1, false), inputs), DataError);
    EXPECT_THROW(RationalData::from_samples(header_of(1, 1, true), bounds), DataError);
  }
  EXPECT_THROW(RationalData::from_samples(header_of(0, 1, false), stream::SampleBlock(0, 1, false)),
               DataError);
}

TEST(RationalData, ReadsDatasetsFromAStream) {
  test::TempFile file("s.alta");
  {
    const int fd = file.open_for_writing();
    stream::StreamWriter w(fd);
    for (int dataset = 0; dataset < 2; ++dataset) {
      stream::Header h = header_of(3, 1, true);
      h.parametrization = param::Parametrization::kRusinThTdPd;
      w.begin(h);
      for (int i = 0; i < 10; ++i) {
        const double u[3] = {0.1 * i, 0.2, 0.3 + dataset}, y = i, lo = i - 0.5, up = i + 1;
        w.append_sample(u, &y, &lo, &up);
      }
      w.finish();
    }
    w.close();
    ::close(fd);
  }
  stream::StreamReader in(file.path());
  RationalData d;
  int datasets = 0;
  while (d.read(in)) {
    EXPECT_EQ(d.count(), 10u);
    EXPECT_EQ(d.dim_in(), 3);
    EXPECT_TRUE(d.has_intervals());
    EXPECT_EQ(*d.upper(4), 5.0);
    EXPECT_DOUBLE_EQ(d.input_max()[0], 0.9);
    EXPECT_DOUBLE_EQ(d.input_min()[2], 0.3 + datasets);
    ++datasets;
  }
  EXPECT_EQ(datasets, 2);
}

}  // namespace
}  // namespace alta::rational
