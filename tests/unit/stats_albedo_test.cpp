#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "alta/error.h"
#include "alta/stats/albedo.h"

namespace alta::stats {
namespace {

constexpr double kPi = std::numbers::pi;

// f = c / pi (Lambert's law): rho = c at every incidence, white sky c.
TEST(Albedo, OfLambertIsItsAlbedoEverywhere) {
  const BrdfValues f = [](const double*, std::size_t n, double* out) {
    for (std::size_t i = 0; i < n; ++i) {
      out[2 * i] = 0.3 / kPi;
      out[2 * i + 1] = 0.9 / kPi;
    }
  };
  AlbedoOptions o;
  o.theta_i = {0, 0.5, 1.2, 1.5};
  const auto a = albedo(f, 2, o);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(a.rho[k][0], 0.3, 1e-13);
    EXPECT_NEAR(a.rho[k][1], 0.9, 1e-13);
    EXPECT_LT(a.error[k][0], 1e-13);
  }
  EXPECT_NEAR(a.white_sky[0], 0.3, 1e-13);
  EXPECT_NEAR(a.white_sky[1], 0.9, 1e-13);
  EXPECT_TRUE(energy_warnings(a).empty());
}

// A normalized cosine lobe about the normal, f = (n + 2) / (2 pi) cos^n
// theta_o, sends all light back at every incidence: rho = 1 (its
// integrand mu^(n+1) is a polynomial the Gauss-Legendre rule integrates
// exactly); an azimuthal ripple (1 + cos 3 phi_o) integrates to nothing.
TEST(Albedo, OfANormalizedLobeIsOne) {
  const BrdfValues f = [](const double* x, std::size_t n, double* out) {
    for (std::size_t i = 0; i < n; ++i) {
      const double mu = std::cos(x[4 * i + 2]);
      out[i] = 22 / (2 * kPi) * std::pow(mu, 20) * (1 + 0.5 * std::cos(3 * x[4 * i + 3]));
    }
  };
  AlbedoOptions o;
  o.theta_i = {0, 0.7};
  const auto a = albedo(f, 1, o);
  EXPECT_NEAR(a.rho[0][0], 1, 1e-13);
  EXPECT_NEAR(a.rho[1][0], 1, 1e-13);
  EXPECT_NEAR(a.white_sky[0], 1, 1e-13);
}

// A lobe that depends on the incidence: f = 3 cos(theta_i) cos(theta_o) /
// pi has rho(theta_i) = 3 cos(theta_i) integral mu^2 dmu dphi / pi =
// 2 cos(theta_i), and white sky 2 integral of 2 mu_i mu_i dmu_i = 4/3. At
// normal incidence it reflects twice what it receives: warned.
TEST(Albedo, FollowsTheIncidenceAndWarnsOfEnergyCreated) {
  const BrdfValues f = [](const double* x, std::size_t n, double* out) {
    for (std::size_t i = 0; i < n; ++i)
      out[i] = 3 * std::cos(x[4 * i]) * std::cos(x[4 * i + 2]) / kPi;
  };
  AlbedoOptions o;
  o.theta_i = {0, kPi / 3};
  const auto a = albedo(f, 1, o);
  EXPECT_NEAR(a.rho[0][0], 2, 1e-12);
  EXPECT_NEAR(a.rho[1][0], 1, 1e-12);
  EXPECT_NEAR(a.white_sky[0], 4.0 / 3, 1e-12);
  const auto w = energy_warnings(a);
  ASSERT_EQ(w.size(), 1u);  // at 60 degrees rho is 1: not more than it receives
  EXPECT_NE(w[0].find("reflects 2 of the light at theta_i = 0 degrees"), std::string::npos) << w[0];
}

TEST(Albedo, RefusesAnglesAndRulesItCannotUse) {
  AlbedoOptions o;
  EXPECT_THROW(o.validate(), UsageError);  // no angle
  o.theta_i = {kPi / 2};
  EXPECT_THROW(o.validate(), UsageError);
  o.theta_i = {-0.1};
  EXPECT_THROW(o.validate(), UsageError);
  o.theta_i = {0};
  o.points = 2;
  EXPECT_THROW(o.validate(), UsageError);
}

}  // namespace
}  // namespace alta::stats
