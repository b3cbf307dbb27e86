#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "alta/error.h"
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

}  // namespace
}  // namespace alta::stats
