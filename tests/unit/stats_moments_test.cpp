#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "alta/error.h"
#include "alta/model/model.h"
#include "alta/rational/rational_function.h"
#include "alta/stats/moments.h"

namespace alta::stats {
namespace {

stream::Header header(int dim_in, int dim_out) {
  stream::Header h;
  h.parametrization = param::Parametrization::kUnknownInput;
  h.dim_in = dim_in;
  h.dim_out = dim_out;
  return h;
}

// The moment of multi-index e (or -1 when not listed).
double mu(const Moments& m, std::vector<int> e, std::size_t c = 0) {
  for (std::size_t k = 0; k < m.indices.size(); ++k)
    if (m.indices[k] == e) return m.mu[k][c];
  return -1;
}
double kappa(const Moments& m, std::vector<int> e, std::size_t c = 0) {
  for (std::size_t k = 0; k < m.indices.size(); ++k)
    if (m.indices[k] == e) return m.kappa[k][c];
  return -1;
}

// A separable Gaussian, means (0.3, -0.2), deviations (0.5, 0.25), on a
// regular grid of +-8 deviations: the trapezoid rule on it converges
// faster than any power of the step, so that the means, variances and
// the vanishing cross and higher cumulants come out to 1e-9.
TEST(Moments, OfASeparableGaussian) {
  const double mx = 0.3, my = -0.2, sx = 0.5, sy = 0.25;
  stream::SampleBlock b(2, 1, false);
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 200; ++j) {
      const double x[2] = {mx + sx * (-8 + 16.0 * i / 200), my + sy * (-8 + 16.0 * j / 200)};
      const double f =
          7 * std::exp(-0.5 * (std::pow((x[0] - mx) / sx, 2) + std::pow((x[1] - my) / sy, 2)));
      b.push_back(x, &f);
    }
  const auto m = moments(header(2, 1), b, {});
  EXPECT_NEAR(m.mu0[0], 7 * 2 * std::numbers::pi * sx * sy, 1e-9);
  EXPECT_NEAR(kappa(m, {1, 0}), mx, 1e-9);
  EXPECT_NEAR(kappa(m, {0, 1}), my, 1e-9);
  EXPECT_NEAR(kappa(m, {2, 0}), sx * sx, 1e-9);
  EXPECT_NEAR(kappa(m, {0, 2}), sy * sy, 1e-9);
  EXPECT_NEAR(mu(m, {2, 0}), sx * sx + mx * mx, 1e-9);
  for (const auto& e : std::vector<std::vector<int>>{
           {1, 1}, {3, 0}, {2, 1}, {1, 2}, {0, 3}, {4, 0}, {3, 1}, {2, 2}, {1, 3}, {0, 4}})
    EXPECT_NEAR(kappa(m, e), 0, 1e-9) << e[0] << e[1];
  EXPECT_EQ(m.indices.size(), 14u);  // 2 + 3 + 4 + 5
  EXPECT_EQ(m.nodes, 201u * 201u);
}

// The partition formula against cumulants computed another way, from
// central moments (kappa2 = c2, kappa3 = c3, kappa4 = c4 - 3 c2^2 and its
// cross forms), on the empirical distribution of random points.
TEST(Moments, JointCumulantsMatchTheCentralMomentFormulas) {
  std::mt19937_64 rng(3);
  std::gamma_distribution<double> g(2.0, 1.0);
  std::vector<double> x(500), y(500);
  for (std::size_t i = 0; i < 500; ++i) {
    x[i] = g(rng);
    y[i] = 0.5 * x[i] + g(rng);
  }
  const auto raw = [&](const std::vector<int>& members) {
    double s = 0;
    for (std::size_t i = 0; i < 500; ++i) {
      double p = 1;
      for (int k : members) p *= k == 0 ? x[i] : y[i];
      s += p;
    }
    return s / 500;
  };
  const double ex = raw({0}), ey = raw({1});
  const auto central = [&](int a, int b) {
    double s = 0;
    for (std::size_t i = 0; i < 500; ++i) s += std::pow(x[i] - ex, a) * std::pow(y[i] - ey, b);
    return s / 500;
  };
  EXPECT_NEAR(joint_cumulant({0}, raw), ex, 1e-12);
  EXPECT_NEAR(joint_cumulant({0, 1}, raw), central(1, 1), 1e-10);
  EXPECT_NEAR(joint_cumulant({0, 0, 1}, raw), central(2, 1), 1e-9);
  EXPECT_NEAR(joint_cumulant({0, 0, 0, 0}, raw), central(4, 0) - 3 * std::pow(central(2, 0), 2),
              1e-8);
  EXPECT_NEAR(joint_cumulant({0, 0, 1, 1}, raw),
              central(2, 2) - central(2, 0) * central(0, 2) - 2 * std::pow(central(1, 1), 2), 1e-8);
  EXPECT_NEAR(joint_cumulant({0, 1, 1, 1}, raw), central(1, 3) - 3 * central(1, 1) * central(0, 2),
              1e-8);
}

// A density symmetric about (0.5, 0.5) on a grid symmetric about it has
// vanishing odd central moments: its odd cumulants are zero.
TEST(Moments, OfASymmetricDatasetHaveNoOddCumulants) {
  stream::SampleBlock b(2, 2, false);
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double x[2] = {i / 20.0, j / 20.0};
      const double u = x[0] - 0.5, v = x[1] - 0.5;
      const double f[2] = {1 + u * u + 3 * v * v + u * u * v * v, std::cos(u) * std::cos(2 * v)};
      b.push_back(x, f);
    }
  const auto m = moments(header(2, 2), b, {});
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_NEAR(kappa(m, {1, 0}, c), 0.5, 1e-12);
    for (const auto& e :
         std::vector<std::vector<int>>{{1, 1}, {3, 0}, {2, 1}, {1, 2}, {0, 3}, {3, 1}, {1, 3}})
      EXPECT_NEAR(kappa(m, e, c), 0, 1e-12) << e[0] << e[1] << " channel " << c;
    EXPECT_GT(kappa(m, {2, 0}, c), 0);
  }
}

TEST(Moments, ChooseTheirCoordinatesAndRefuseWhatTheyCannotDo) {
  stream::SampleBlock b(3, 1, false);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const double x[3] = {double(i), double(j), double(k)};
        const double f = 1 + i;
        b.push_back(x, &f);
      }
  MomentOptions o;
  o.dims = {2, 0};
  o.max_order = 2;
  const auto m = moments(header(3, 1), b, o);
  EXPECT_EQ(m.dim_names, (std::vector<std::string>{"x2", "x0"}));
  EXPECT_EQ(m.indices.size(), 5u);
  EXPECT_NEAR(kappa(m, {1, 0}), 1, 1e-12);  // x2's mean: f does not depend on it
  // x0 under equal cells and f = 1, 2, 3: (0 * 1 + 1 * 2 + 2 * 3) / 6.
  EXPECT_NEAR(kappa(m, {0, 1}), 8.0 / 6, 1e-12);
  // On unequal nodes 0, 1, 3 (cells 1, 1.5, 2): f = 1 weighs x0 as
  // (0 * 1 + 1 * 1.5 + 3 * 2) / 4.5.
  stream::SampleBlock u(1, 1, false);
  for (double x : {0.0, 1.0, 3.0}) {
    const double f = 1;
    u.push_back(&x, &f);
  }
  EXPECT_NEAR(kappa(moments(header(1, 1), u, {}), {1}), 7.5 / 4.5, 1e-12);
  EXPECT_NEAR(moments(header(1, 1), u, {}).mu0[0], 4.5, 1e-12);
  o.dims = {3};
  EXPECT_THROW(moments(header(3, 1), b, o), UsageError);
  o.dims = {0, 0};
  EXPECT_THROW(moments(header(3, 1), b, o), UsageError);
  o = {};
  o.max_order = 5;
  EXPECT_THROW(moments(header(3, 1), b, o), UsageError);
  EXPECT_THROW(moments(header(3, 1), stream::SampleBlock(3, 1, false), {}), DataError);
  stream::SampleBlock zero(1, 1, false);
  for (double x : {0.0, 1.0}) {
    const double f = 0;
    zero.push_back(&x, &f);
  }
  EXPECT_THROW(moments(header(1, 1), zero, {}), DataError);
  o = {};
  o.alta = true;
  EXPECT_THROW(moments(header(3, 1), b, o), DataError);  // not a 2-D slice
}

// integral over [lo, hi] of u^e ((u - c) / h)^a du, c and h the interval's
// centre and half width: with u = c + h t, h sum_i C(e, i) c^(e-i) h^i
// integral over [-1, 1] of t^(i+a), which is 2 / (i + a + 1) or 0.
double monomial_integral(int e, int a, double lo, double hi) {
  const double c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  double total = 0, binomial = 1;
  for (int i = 0; i <= e; ++i) {
    if ((i + a) % 2 == 0) total += binomial * std::pow(c, e - i) * std::pow(h, i) * 2 / (i + a + 1);
    binomial = binomial * (e - i) / (i + 1);
  }
  return h * total;
}

// A cubic polynomial in two coordinates (a rational function whose
// denominator is 1) on the box [0, 2] x [-1, 3]: its moments to order 4
// integrate polynomials of degree 7, which the Gauss-Legendre rules
// integrate exactly; each is checked against the integral worked out term
// by term, and the estimated errors are rounding.
TEST(Moments, OfAPolynomialModelOnABoxAreExact) {
  const std::vector<double> lo = {0, -1}, hi = {2, 3};
  rational::RationalFunction f(rational::Basis::kMonomial, 2, 2, 10, 1, lo, hi);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  for (int c = 0; c < 2; ++c)
    for (double& a : f.numerator(c)) a = u(rng);
  const auto exact = [&](int c, int e0, int e1) {
    double total = 0;
    for (int j = 0; j < 10; ++j) {
      const auto alpha = f.basis_functions().exponents(j);
      total += f.numerator(c)[static_cast<std::size_t>(j)] *
               monomial_integral(e0, alpha[0], lo[0], hi[0]) *
               monomial_integral(e1, alpha[1], lo[1], hi[1]);
    }
    return total;
  };
  const auto model = model::Model::from_rational(param::Parametrization::kUnknownInput, f);
  const auto box = integration_box(model, std::nullopt, {}, {});
  EXPECT_EQ(box.min, lo);
  EXPECT_EQ(box.max, hi);
  MomentOptions o;
  o.points = 8;  // 8 and 16 points: exact to degree 15
  const auto m = moments(model, box, o);
  for (std::size_t c = 0; c < 2; ++c) {
    const double mu0 = exact(static_cast<int>(c), 0, 0);
    EXPECT_NEAR(m.mu0[c], mu0, 1e-9 * mu0);
    EXPECT_LT(m.mu0_error[c], 1e-12 * mu0);
    for (std::size_t k = 0; k < m.indices.size(); ++k) {
      const double want = exact(static_cast<int>(c), m.indices[k][0], m.indices[k][1]) / mu0;
      EXPECT_NEAR(m.mu[k][c], want, 1e-9 * std::max(1.0, std::abs(want))) << moment_name(m, k);
      EXPECT_LT(m.mu_error[k][c], 1e-11 * std::max(1.0, std::abs(want)));
    }
  }
  EXPECT_EQ(m.nodes, 16u * 16u);
}

// Lambert's kd / pi over MERL's box in RUSIN_TH_TD_PD: under dwi dwo its
// integral is kd / pi times the measure of every pair above the horizon
// with phi_d in [0, pi], half of (2 pi)^2; under the coordinates' measure
// the part of the box above the horizon, (pi/2)^2 pi less what lies below.
// Where the horizon cuts the box the rule converges slowly: the printed
// error must still bound the true one.
TEST(Moments, OfLambertOverMerlsBoxBoundTheirError) {
  const auto model = model::Model::parse("lambert", 1);
  const double kd = model.parameter("kd").values[0];
  const auto box = integration_box(model, std::nullopt, {}, {});
  EXPECT_EQ(box.parametrization, param::Parametrization::kRusinThTdPd);
  MomentOptions o;
  o.measure = Measure::kSolidAngle;
  o.max_order = 1;
  const auto m = moments(model, box, o);
  const double want = kd / std::numbers::pi * 2 * std::numbers::pi * std::numbers::pi;
  EXPECT_LE(std::abs(m.mu0[0] - want), m.mu0_error[0]) << m.mu0[0] << " vs " << want;
  EXPECT_LT(m.mu0_error[0], 1e-2 * want);
  // phi_d's mean is pi/2 by the symmetry of the pairs about phi_d = pi/2.
  EXPECT_NEAR(kappa(m, {0, 0, 1}), std::numbers::pi / 2, 1e-9);
  // Slices carry no solid-angle measure; a box in them is 2-D.
  EXPECT_THROW(
      moments(model, integration_box(model, param::Parametrization::kRusinThTd, {}, {}), o),
      DataError);
  EXPECT_THROW(integration_box(model, param::Parametrization::kRusinThTd, {0, 0, 0}, {1, 1, 1}),
               UsageError);
  EXPECT_THROW(integration_box(model, param::Parametrization::kRusinThTd, {0, 0}, {1, 0}),
               UsageError);
  EXPECT_THROW(integration_box(model, param::Parametrization::kSphericalTlPlTvPv, {}, {}),
               UsageError);  // no default box
  o.points = 1024;
  EXPECT_THROW(moments(model, box, o), UsageError);  // 2048^3 nodes
  // An analytic model has no value at coordinates that are not directions.
  EXPECT_THROW(integration_box(model, param::Parametrization::kUnknownInput, {0}, {1}), UsageError);
  // Nor a rational model of UNKNOWN_INPUT at directions.
  rational::RationalFunction f(rational::Basis::kMonomial, 2, 1, 3, 1, {0, 0}, {1, 1});
  const auto r = model::Model::from_rational(param::Parametrization::kUnknownInput, f);
  EXPECT_THROW(moments(r, integration_box(r, param::Parametrization::kRusinThTd, {}, {}), {}),
               DataError);
}

// A constant on a grid of SPHERICAL_TL_PL_TV_PV covering both hemispheres:
// under dwi dwo its integral is the constant times (2 pi)^2, to the grid's
// second-order accuracy.
TEST(Moments, OfDataUnderSolidAngle) {
  stream::Header h = header(4, 1);
  h.parametrization = param::Parametrization::kSphericalTlPlTvPv;
  stream::SampleBlock b(4, 1, false);
  const int n = 16;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j)
      for (int k = 0; k < n; ++k)
        for (int l = 0; l < 2 * n; ++l) {
          // Cell centres, so that the cells tile [0, pi/2] x [0, 2 pi] twice.
          const std::vector<double> x = {
              (i + 0.5) * std::numbers::pi / 2 / n, (j + 0.5) * std::numbers::pi / n,
              (k + 0.5) * std::numbers::pi / 2 / n, (l + 0.5) * std::numbers::pi / n};
          const double f = 0.25;
          b.push_back(x.data(), &f);
        }
  MomentOptions o;
  o.measure = Measure::kSolidAngle;
  o.max_order = 1;
  const auto m = moments(h, b, o);
  const double want = 0.25 * 4 * std::numbers::pi * std::numbers::pi;
  EXPECT_NEAR(m.mu0[0], want, 2e-3 * want);
  EXPECT_NEAR(kappa(m, {0, 1, 0, 0}), std::numbers::pi, 1e-9);
  o.alta = true;
  EXPECT_THROW(moments(h, b, o), UsageError);
}

}  // namespace
}  // namespace alta::stats
