#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/param/parametrization.h"
#include "alta/param/solid_angle.h"

namespace alta::param {
namespace {

using P = Parametrization;
constexpr double kPi = std::numbers::pi;

double density(P p, std::vector<double> x) {
  double d = 0;
  solid_angle_density(p, x.data(), 1, &d);
  return d;
}

// The densities whose formulas are known: sin theta_l sin theta_v in
// spherical coordinates, Rusinkiewicz's 4 cos theta_d sin theta_h
// sin theta_d (times 2 pi with phi_h integrated out), and 2 pi sin theta_v
// sin theta_l for the isotropic spherical triple.
TEST(SolidAngle, MatchesTheKnownDensities) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> t(0.05, 1.5), a(0.1, 6.2), half(0.1, 3.1);
  for (int i = 0; i < 200; ++i) {
    const double t1 = t(rng), t2 = t(rng), a1 = a(rng), a2 = a(rng), h = half(rng);
    EXPECT_NEAR(density(P::kSphericalTlPlTvPv, {t1, a1, t2, a2}), std::sin(t1) * std::sin(t2),
                1e-9);
    EXPECT_NEAR(density(P::kRusinThPhTdPd, {t1, a1, t2, a2}),
                4 * std::cos(t2) * std::sin(t1) * std::sin(t2), 1e-9);
    EXPECT_NEAR(density(P::kRusinThTdPd, {t1, t2, h}),
                8 * kPi * std::cos(t2) * std::sin(t1) * std::sin(t2), 1e-8);
    EXPECT_NEAR(density(P::kIsotropicTvTlDphi, {t1, t2, a1}), 2 * kPi * std::sin(t1) * std::sin(t2),
                1e-8);
  }
}

// The 3-coordinate parametrizations it takes fix the pair up to a rotation
// about the normal: their coordinates do not change when the pair turns.
// The 3-coordinate ones it refuses do change (they see the azimuth) or
// do not determine the pair.
TEST(SolidAngle, TakesTheIsotropicTriplesAndTheFullPairs) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (P p : all_parametrizations()) {
    const int d = dimension(p);
    if (!has_solid_angle_density(p)) {
      std::vector<double> x(static_cast<std::size_t>(std::max(d, 1)), 0.3);
      double out = 0;
      EXPECT_THROW(solid_angle_density(p, x.data(), 1, &out), DataError) << name(p);
      continue;
    }
    EXPECT_TRUE(d == 3 || d == 4) << name(p);
    if (d != 3) continue;
    for (int i = 0; i < 50; ++i) {
      double dirs[6], turned[6];
      for (int v = 0; v < 2; ++v) {
        double* w = dirs + 3 * v;
        w[0] = u(rng), w[1] = u(rng), w[2] = 0.2 + std::abs(u(rng));
        const double n = std::hypot(w[0], w[1], w[2]);
        for (int k = 0; k < 3; ++k) w[k] /= n;
      }
      const double r = 2 * kPi * (u(rng) + 1) / 2, c = std::cos(r), s = std::sin(r);
      for (int v = 0; v < 2; ++v) {
        turned[3 * v] = c * dirs[3 * v] - s * dirs[3 * v + 1];
        turned[3 * v + 1] = s * dirs[3 * v] + c * dirs[3 * v + 1];
        turned[3 * v + 2] = dirs[3 * v + 2];
      }
      double x[3], y[3];
      from_cartesian(p, dirs, 1, x);
      from_cartesian(p, turned, 1, y);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(x[k], y[k], 1e-9) << name(p) << " " << k;
    }
  }
  for (P p : {P::kRusinVh, P::kSchlickVk, P::kRusinThPhTd, P::kRusinThTd, P::kCartesian,
              P::kRusinVhVd, P::kCosTh})
    EXPECT_FALSE(has_solid_angle_density(p)) << name(p);
}

// For every parametrization it takes, with no formula to compare with: the
// measure of a box B of coordinates, integrated from the density, is the
// probability that a pair drawn uniformly from the two hemispheres has its
// coordinates in B, times (2 pi)^2. Drawn a million times, the probability's
// error is well within 5 standard deviations.
TEST(SolidAngle, MeasuresABoxAsUniformPairsFallInIt) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  const auto uniform_direction = [&](double* w) {
    const double z = u(rng), phi = 2 * kPi * u(rng), s = std::sqrt(1 - z * z);
    w[0] = s * std::cos(phi), w[1] = s * std::sin(phi), w[2] = z;
  };
  constexpr int kDraws = 1000000;
  std::vector<double> pairs(6 * kDraws);
  for (int i = 0; i < kDraws; ++i) {
    uniform_direction(&pairs[6 * i]);
    uniform_direction(&pairs[6 * i + 3]);
  }
  for (P p : all_parametrizations()) {
    if (!has_solid_angle_density(p)) continue;
    const int d = dimension(p);
    const auto du = static_cast<std::size_t>(d);
    // A box around a pair well above the horizon, as large as it can be
    // while each of its corners is a pair above the horizon that converts
    // back to itself (a box reaching coordinates no pair has would hold
    // measure that no draw can fall in).
    const double centre_pair[6] = {0.55,  0.25, std::sqrt(1 - 0.365),
                                   -0.45, 0.5,  std::sqrt(1 - 0.4525)};
    std::vector<double> centre(du);
    from_cartesian(p, centre_pair, 1, centre.data());
    std::vector<double> lo(du), hi(du);
    for (double half = 0.4;; half /= 1.25) {
      bool fits = true;
      for (std::size_t corner = 0; corner < (std::size_t{1} << du); ++corner) {
        std::vector<double> x(du), back(du);
        for (std::size_t k = 0; k < du; ++k) x[k] = centre[k] + (corner >> k & 1 ? half : -half);
        double w[6];
        to_cartesian(p, x.data(), 1, w);
        from_cartesian(p, w, 1, back.data());
        fits = fits && w[2] > 0 && w[5] > 0;
        for (std::size_t k = 0; k < du; ++k) fits = fits && std::abs(back[k] - x[k]) < 1e-9;
      }
      if (!fits) continue;
      for (std::size_t k = 0; k < du; ++k) lo[k] = centre[k] - half, hi[k] = centre[k] + half;
      break;
    }
    std::vector<double> coords(du * kDraws);
    from_cartesian(p, pairs.data(), kDraws, coords.data());
    int inside = 0;
    for (int i = 0; i < kDraws; ++i) {
      bool in = true;
      for (std::size_t k = 0; k < du; ++k) {
        const double x = coords[static_cast<std::size_t>(i) * du + k];
        in = in && x >= lo[k] && x <= hi[k];
      }
      inside += in;
    }
    // The box's measure by the midpoint rule on 16 points per coordinate.
    const int n = 16;
    std::size_t nodes = 1;
    for (std::size_t k = 0; k < du; ++k) nodes *= n;
    std::vector<double> x(nodes * du), dens(nodes);
    for (std::size_t i = 0; i < nodes; ++i) {
      std::size_t rest = i;
      for (std::size_t k = du; k-- > 0;) {
        x[i * du + k] = lo[k] + (hi[k] - lo[k]) * ((rest % n) + 0.5) / n;
        rest /= n;
      }
    }
    solid_angle_density(p, x.data(), nodes, dens.data());
    double measure = 0;
    for (double v : dens) measure += v;
    for (std::size_t k = 0; k < du; ++k) measure *= (hi[k] - lo[k]) / n;
    const double prob = static_cast<double>(inside) / kDraws;
    const double sigma = std::sqrt(prob * (1 - prob) / kDraws);
    EXPECT_GT(inside, 1000) << name(p);
    EXPECT_NEAR(measure / (4 * kPi * kPi), prob, 5 * sigma + 2e-3 * prob) << name(p);
  }
}

}  // namespace
}  // namespace alta::param
