// Tests of the parametrizations: names, dimensions, round trips through
// CARTESIAN from directions and from coordinates, conversions between
// parametrizations, exact values, MERL's grid, and robustness where angles
// are undefined.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/param/parametrization.h"

namespace alta::param {
namespace {

using P = Parametrization;

constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 1e-9;

struct Vec3 {
  double x, y, z;
};

double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length(Vec3 a) { return std::sqrt(dot(a, a)); }
double polar(Vec3 a) { return std::atan2(std::hypot(a.x, a.y), a.z); }
Vec3 spherical(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}
Vec3 mirrored(Vec3 v) { return {-v.x, -v.y, v.z}; }

// A pair as CARTESIAN stores it: V (wo) first, then L (wi).
using Pair = std::array<double, 6>;
Pair make_pair(Vec3 v, Vec3 l) { return {v.x, v.y, v.z, l.x, l.y, l.z}; }
Vec3 view_of(const double* pair) { return {pair[0], pair[1], pair[2]}; }
Vec3 light_of(const double* pair) { return {pair[3], pair[4], pair[5]}; }

std::vector<double> to_directions(P p, const std::vector<double>& coords) {
  const std::size_t n = coords.size() / dimension(p);
  std::vector<double> directions(n * kCartesianDim);
  to_cartesian(p, coords.data(), n, directions.data());
  return directions;
}

std::vector<double> to_coordinates(P p, const std::vector<double>& directions) {
  const std::size_t n = directions.size() / kCartesianDim;
  std::vector<double> coords(n * dimension(p));
  from_cartesian(p, directions.data(), n, coords.data());
  return coords;
}

std::vector<double> convert(P from, P to, const std::vector<double>& coords) {
  return to_coordinates(to, to_directions(from, coords));
}

// Coordinates that are azimuths, and so compare modulo 2 pi.
bool wraps(P p, int index) {
  switch (p) {
    case P::kRusinThTdPd:
    case P::kIsotropicTvTlDphi:
    case P::kStark3d:
    case P::kNeumann3d:
      return index == 2;
    case P::kRusinThPhTdPd:
    case P::kSphericalTlPlTvPv:
      return index == 1 || index == 3;
    case P::kRusinThPhTd:
    case P::kSchlickTkPk:
    case P::kIsotropicTdPd:
      return index == 1;
    default:
      return false;
  }
}

// The parametrizations that determine a pair completely.
bool is_full(P p) {
  return p == P::kRusinThPhTdPd || p == P::kRusinVhVd || p == P::kSphericalTlPlTvPv ||
         p == P::kStereographic || p == P::kCartesian;
}

// The 3-D parametrizations that determine a pair up to a rotation about the
// normal.
bool is_isotropic_3d(P p) {
  return p == P::kRusinThTdPd || p == P::kIsotropicTvTlDphi || p == P::kIsotropicTlTvProjDphi ||
         p == P::kSchlickTlTkProjDphi || p == P::kRetroTlTvlProjDphi || p == P::kStark3d ||
         p == P::kNeumann3d;
}

double coordinate_error(P p, int index, double a, double b) {
  if (wraps(p, index)) return std::abs(std::remainder(a - b, 2 * kPi));
  return std::abs(a - b) / std::max(1.0, std::abs(a));
}

std::vector<P> directional() {
  std::vector<P> result;
  for (P p : all_parametrizations()) {
    if (is_directional(p)) result.push_back(p);
  }
  return result;
}

std::string describe(const double* values, int n) {
  std::ostringstream out;
  out.precision(17);
  out << "(";
  for (int i = 0; i < n; ++i) out << (i ? ", " : "") << values[i];
  out << ")";
  return out.str();
}

// Collects failures over many samples and reports the first few in full.
class Failures {
 public:
  void add(const std::string& what) {
    if (++count_ <= 5) ADD_FAILURE() << what;
  }
  int count() const { return count_; }

 private:
  int count_ = 0;
};

class Sampler {
 public:
  explicit Sampler(unsigned seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  Vec3 upper() {
    const double z = uniform(0, 1);
    const double phi = uniform(-kPi, kPi);
    const double s = std::sqrt(1 - z * z);
    return {s * std::cos(phi), s * std::sin(phi), z};
  }
  Vec3 sphere() {
    const double z = uniform(-1, 1);
    const double phi = uniform(-kPi, kPi);
    const double s = std::sqrt(1 - z * z);
    return {s * std::cos(phi), s * std::sin(phi), z};
  }
  Vec3 horizon() {
    const double phi = uniform(-kPi, kPi);
    return {std::cos(phi), std::sin(phi), 0};
  }

 private:
  std::mt19937_64 engine_;
};

// Pairs above the horizon where some angle is undefined or some vector
// vanishes: normal incidence, grazing, V = L (retro-reflection), L = V
// mirrored (H along the normal), V = -L on the horizon, signed zeros.
std::vector<Pair> degenerate_upper_pairs() {
  Sampler s(7);
  const Vec3 n{0, 0, 1};
  const Vec3 negative_zero_normal{-0.0, 0.0, 1.0};
  const Vec3 all_negative_zero_normal{-0.0, -0.0, 1.0};
  std::vector<Pair> pairs = {
      make_pair(n, n),
      make_pair(negative_zero_normal, all_negative_zero_normal),
      make_pair(negative_zero_normal, {0.6, 0.0, 0.8}),
      make_pair({0.6, -0.0, 0.8}, negative_zero_normal),
      make_pair({1, 0, 0}, {-1, 0, 0}),
      make_pair({-1, -0.0, 0}, {1, 0.0, 0}),
      make_pair({1, 0, 0}, {0, 1, 0}),
      make_pair({1, 0, 0}, {1, 0, 0}),
      make_pair({0, 1, 0}, {0, 1, 0}),
      make_pair({-0.6, -0.0, 0.8}, {0.6, 0.0, 0.8}),
      make_pair({0.0, -0.6, 0.8}, {-0.0, 0.6, 0.8}),
      make_pair(n, {1, 0, 0}),
      make_pair({0, -1, 0}, n),
  };
  for (int i = 0; i < 8; ++i) {
    const Vec3 v = s.upper();
    const Vec3 h = s.horizon();
    pairs.push_back(make_pair(n, v));                // V at the normal
    pairs.push_back(make_pair(v, n));                // L at the normal
    pairs.push_back(make_pair(v, v));                // retro-reflection
    pairs.push_back(make_pair(v, mirrored(v)));      // mirror, H = N
    pairs.push_back(make_pair(h, h));                // grazing retro
    pairs.push_back(make_pair(h, {-h.x, -h.y, 0}));  // grazing, V = -L
    pairs.push_back(make_pair(h, v));                // one grazing
    pairs.push_back(make_pair(v, s.horizon()));      // the other grazing
    pairs.push_back(make_pair(h, s.horizon()));      // both grazing
  }
  return pairs;
}

std::vector<double> random_upper_directions(int n, unsigned seed) {
  Sampler s(seed);
  std::vector<double> directions;
  for (int i = 0; i < n; ++i) {
    const Pair pair = make_pair(s.upper(), s.upper());
    directions.insert(directions.end(), pair.begin(), pair.end());
  }
  return directions;
}

std::vector<double> upper_test_directions() {
  std::vector<double> directions = random_upper_directions(10000, 20240601);
  for (const Pair& pair : degenerate_upper_pairs()) {
    directions.insert(directions.end(), pair.begin(), pair.end());
  }
  return directions;
}

// Coordinates inside each parametrization's valid range, away from the
// configurations where an angle is undefined.
std::vector<double> sample_coordinates(P p, Sampler& s) {
  const double h = kPi / 2;
  auto projected = [&](double lo, double hi) {
    const double theta = s.uniform(lo, hi);
    const double phi = s.uniform(-kPi, kPi);
    return std::array<double, 2>{theta * std::cos(phi), theta * std::sin(phi)};
  };
  switch (p) {
    case P::kCosTh:
    case P::kCosTk:
      return {s.uniform(0, 1)};
    case P::kCosTlv:
    case P::kCosTlr:
      return {s.uniform(-1, 1)};
    case P::kRusinThTd:
      return {s.uniform(0, h), s.uniform(0, h - 0.01)};
    case P::kCosThTd:
      return {s.uniform(0, 1), s.uniform(0.01, 1)};
    case P::kIsotropicTvProjDphi: {
      const auto xy = projected(0.001, h);
      return {xy[0], xy[1]};
    }
    case P::kStark2d:
    case P::kNeumann2d:
      for (;;) {
        const double a = s.uniform(0, 1);
        const double b = s.uniform(0, 1);
        if (a * a + b * b < 1) return {a, b};
      }
    case P::kRusinThTdPd:
      return {s.uniform(0, h), s.uniform(0.001, h - 0.01), s.uniform(-kPi, kPi)};
    case P::kIsotropicTvTlDphi:
      return {s.uniform(0.001, h), s.uniform(0.001, h), s.uniform(-kPi, kPi)};
    case P::kRusinVh:
    case P::kSchlickVk: {
      const Vec3 v = s.upper();
      return {v.x, v.y, v.z};
    }
    case P::kIsotropicTlTvProjDphi: {
      const auto xy = projected(0.001, h);
      return {s.uniform(0.001, h), xy[0], xy[1]};
    }
    case P::kSchlickTlTkProjDphi:
      // K bisects V and L's mirror R, so R . K > 0.
      for (;;) {
        const double theta_l = s.uniform(0.001, h);
        const auto xy = projected(0.001, h);
        const double theta_k = std::hypot(xy[0], xy[1]);
        const Vec3 k = spherical(theta_k, std::atan2(-xy[1], xy[0]));
        const Vec3 r = mirrored(spherical(theta_l, 0));
        if (dot(r, k) > 0.01) return {theta_l, xy[0], xy[1]};
      }
    case P::kRetroTlTvlProjDphi: {
      const auto xy = projected(0.001, kPi - 0.001);
      return {s.uniform(0.001, h), xy[0], xy[1]};
    }
    case P::kStark3d:
      for (;;) {
        const double a = s.uniform(0.001, 1);
        const double b = s.uniform(0.001, 1);
        if (a * a + b * b < 0.999) return {a, b, s.uniform(-kPi, kPi)};
      }
    case P::kNeumann3d:
      for (;;) {
        const double a = s.uniform(0.001, 1);
        const double b = s.uniform(0.001, 1);
        const double phi = s.uniform(-kPi, kPi);
        const double bx = b * std::cos(phi);
        const double by = b * std::sin(phi);
        if ((a - bx) * (a - bx) + by * by < 0.999 && (a + bx) * (a + bx) + by * by < 0.999) {
          return {a, b, phi};
        }
      }
    case P::kRusinThPhTdPd:
      return {s.uniform(0.001, h), s.uniform(-kPi, kPi), s.uniform(0.001, h - 0.01),
              s.uniform(-kPi, kPi)};
    case P::kRusinThPhTd:
      return {s.uniform(0.001, h), s.uniform(-kPi, kPi), s.uniform(0, h - 0.01)};
    case P::kRusinVhVd: {
      const Vec3 half = spherical(s.uniform(0.001, h), s.uniform(-kPi, kPi));
      const Vec3 d = spherical(s.uniform(0.001, h - 0.01), s.uniform(-kPi, kPi));
      return {half.x, half.y, half.z, d.x, d.y, d.z};
    }
    case P::kSchlickTkPk:
      return {s.uniform(0.001, h), s.uniform(-kPi, kPi)};
    case P::kIsotropicTvTl:
      return {s.uniform(0, h), s.uniform(0, h)};
    case P::kIsotropicTdPd:
      return {s.uniform(0.001, h - 0.01), s.uniform(-kPi, kPi)};
    case P::kSphericalTlPlTvPv:
      return {s.uniform(0.001, h), s.uniform(-kPi, kPi), s.uniform(0.001, h), s.uniform(-kPi, kPi)};
    case P::kStereographic: {
      const auto a = projected(0, 1);
      const auto b = projected(0, 1);
      return {a[0], a[1], b[0], b[1]};
    }
    case P::kCartesian: {
      const Pair pair = make_pair(s.sphere(), s.sphere());
      return {pair.begin(), pair.end()};
    }
    case P::kUnknownInput:
      break;
  }
  return {};
}

void check_unit_and_finite(const std::vector<double>& directions, Failures& failures,
                           const std::string& context) {
  for (std::size_t i = 0; i < directions.size(); i += 3) {
    const Vec3 v{directions[i], directions[i + 1], directions[i + 2]};
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) ||
        std::abs(length(v) - 1) > 1e-12) {
      failures.add(context + ": not a unit vector: " + describe(&directions[i], 3));
    }
  }
}

class ParamRoundTrip : public testing::TestWithParam<P> {};

// d -> c -> d2 -> c2: c2 = c always; d2 = d for full parametrizations, d2 a
// rotation of d about the normal for isotropic 3-D ones; d2 above the
// horizon like d.
TEST_P(ParamRoundTrip, FromUpperHemisphereDirections) {
  const P p = GetParam();
  const int dim = dimension(p);
  const std::vector<double> d = upper_test_directions();
  const std::vector<double> c = to_coordinates(p, d);
  const std::vector<double> d2 = to_directions(p, c);
  const std::vector<double> c2 = to_coordinates(p, d2);
  const std::size_t n = d.size() / kCartesianDim;
  ASSERT_GE(n, 10000u);

  Failures failures;
  check_unit_and_finite(d2, failures, "to_cartesian");
  for (std::size_t i = 0; i < n; ++i) {
    const double* pair = &d[kCartesianDim * i];
    const double* pair2 = &d2[kCartesianDim * i];
    auto where = [&] {
      return "sample " + std::to_string(i) + " " + describe(pair, 6) + " -> " +
             describe(&c[dim * i], dim) + " -> " + describe(pair2, 6) + " -> " +
             describe(&c2[dim * i], dim);
    };
    for (int k = 0; k < dim; ++k) {
      if (!std::isfinite(c[dim * i + k])) failures.add("not finite: " + where());
      if (!(coordinate_error(p, k, c[dim * i + k], c2[dim * i + k]) <= kTolerance)) {
        failures.add("c2 != c at " + std::to_string(k) + ": " + where());
      }
    }
    if (pair2[2] < -1e-12 || pair2[5] < -1e-12) {
      failures.add("below the horizon: " + where());
    }
    if (is_full(p)) {
      for (int k = 0; k < 6; ++k) {
        if (!(std::abs(pair[k] - pair2[k]) <= kTolerance)) {
          failures.add("d2 != d: " + where());
        }
      }
    }
    if (is_isotropic_3d(p)) {
      // Projected coordinates fix a z component through sqrt(1 - x^2 - y^2),
      // which turns rounding into errors of sqrt(1e-16) on the horizon.
      const double tolerance = p == P::kStark3d || p == P::kNeumann3d ? 5e-8 : kTolerance;
      const Vec3 v = view_of(pair), l = light_of(pair);
      const Vec3 v2 = view_of(pair2), l2 = light_of(pair2);
      const double cross_z = v.x * l.y - v.y * l.x;
      const double cross_z2 = v2.x * l2.y - v2.y * l2.x;
      if (!(std::abs(v.z - v2.z) <= tolerance && std::abs(l.z - l2.z) <= tolerance &&
            std::abs(dot(v, l) - dot(v2, l2)) <= tolerance &&
            std::abs(cross_z - cross_z2) <= tolerance)) {
        failures.add("d2 is not d rotated about the normal: " + where());
      }
    }
  }
  EXPECT_EQ(failures.count(), 0);
}

class ParamIsotropicRoundTrip : public testing::TestWithParam<P> {};

// In isotropic 3-D parametrizations pairs keep theta_i, theta_o and
// |phi_i - phi_o|, as the angles themselves.
TEST_P(ParamIsotropicRoundTrip, KeepsElevationsAndAzimuthDifference) {
  const P p = GetParam();
  const std::vector<double> d = random_upper_directions(10000, 99);
  const std::vector<double> d2 = to_directions(p, to_coordinates(p, d));
  Failures failures;
  for (std::size_t i = 0; i < d.size(); i += kCartesianDim) {
    const Vec3 v = view_of(&d[i]), l = light_of(&d[i]);
    const Vec3 v2 = view_of(&d2[i]), l2 = light_of(&d2[i]);
    const double dphi = std::atan2(l.y, l.x) - std::atan2(v.y, v.x);
    const double dphi2 = std::atan2(l2.y, l2.x) - std::atan2(v2.y, v2.x);
    const double difference = std::abs(std::remainder(std::abs(dphi), 2 * kPi)) -
                              std::abs(std::remainder(std::abs(dphi2), 2 * kPi));
    if (!(std::abs(polar(v) - polar(v2)) <= kTolerance &&
          std::abs(polar(l) - polar(l2)) <= kTolerance && std::abs(difference) <= kTolerance)) {
      failures.add(describe(&d[i], 6) + " -> " + describe(&d2[i], 6));
    }
  }
  EXPECT_EQ(failures.count(), 0);
}

// c -> d -> c2 for coordinates drawn from the parametrization's range.
TEST_P(ParamRoundTrip, FromCoordinatesInRange) {
  const P p = GetParam();
  const int dim = dimension(p);
  Sampler s(12345 + static_cast<unsigned>(p));
  std::vector<double> c;
  for (int i = 0; i < 10000; ++i) {
    const std::vector<double> sample = sample_coordinates(p, s);
    ASSERT_EQ(static_cast<int>(sample.size()), dim);
    c.insert(c.end(), sample.begin(), sample.end());
  }
  const std::vector<double> d = to_directions(p, c);
  const std::vector<double> c2 = to_coordinates(p, d);
  Failures failures;
  check_unit_and_finite(d, failures, "to_cartesian");
  for (std::size_t i = 0; i < c.size(); i += dim) {
    for (int k = 0; k < dim; ++k) {
      if (!(coordinate_error(p, k, c[i + k], c2[i + k]) <= kTolerance)) {
        failures.add(describe(&c[i], dim) + " -> " + describe(&d[i / dim * kCartesianDim], 6) +
                     " -> " + describe(&c2[i], dim));
      }
    }
  }
  EXPECT_EQ(failures.count(), 0);
}

// Pairs anywhere on the sphere, and the poles: finite coordinates that
// round-trip, never NaN.
TEST_P(ParamRoundTrip, AnywhereOnTheSphere) {
  const P p = GetParam();
  const int dim = dimension(p);
  Sampler s(4242);
  std::vector<double> d;
  for (int i = 0; i < 10000; ++i) {
    const Pair pair = make_pair(s.sphere(), s.sphere());
    d.insert(d.end(), pair.begin(), pair.end());
  }
  const Vec3 south{0, 0, -1}, north{0, 0, 1};
  for (const Pair& pair :
       {make_pair(south, south), make_pair(south, north), make_pair(north, south),
        make_pair({0.6, 0, -0.8}, {-0.6, 0, 0.8}), make_pair({0.6, 0, -0.8}, {0.6, 0, 0.8})}) {
    d.insert(d.end(), pair.begin(), pair.end());
  }
  const std::vector<double> c = to_coordinates(p, d);
  const std::vector<double> d2 = to_directions(p, c);
  const std::vector<double> c2 = to_coordinates(p, d2);
  Failures failures;
  check_unit_and_finite(d2, failures, "to_cartesian");
  for (std::size_t i = 0; i < c.size(); i += dim) {
    // When V = -L every vector perpendicular to them is a half vector, and
    // theta_h cannot come back.
    const double* pair = &d[i / dim * kCartesianDim];
    const bool opposite = dot(view_of(pair), light_of(pair)) < -1 + 1e-9;
    for (int k = 0; k < dim; ++k) {
      const bool finite = std::isfinite(c[i + k]);
      if (opposite) {
        if (!finite) failures.add("not finite: " + describe(pair, 6));
        continue;
      }
      // Stereographic coordinates grow without bound near the south pole.
      const double tolerance = p == P::kStereographic ? 1e-9 * (1 + std::abs(c[i + k])) : 1e-8;
      if (!finite || !(coordinate_error(p, k, c[i + k], c2[i + k]) <= tolerance)) {
        failures.add(describe(&d[i / dim * kCartesianDim], 6) + " -> " + describe(&c[i], dim) +
                     " -> " + describe(&c2[i], dim));
      }
    }
  }
  EXPECT_EQ(failures.count(), 0);
}

// Coordinates outside any valid range still give unit vectors, but for
// CARTESIAN, which is copied as it is.
TEST_P(ParamRoundTrip, OutOfRangeCoordinatesGiveUnitVectors) {
  const P p = GetParam();
  Sampler s(777);
  std::vector<double> c(5000 * dimension(p));
  for (double& x : c) x = s.uniform(-4, 4);
  std::fill(c.begin(), c.begin() + dimension(p), 0.0);  // zero vectors too
  const std::vector<double> d = to_directions(p, c);
  if (p == P::kCartesian) {
    EXPECT_EQ(d, c);
    return;
  }
  Failures failures;
  check_unit_and_finite(d, failures, std::string(name(p)));
  EXPECT_EQ(failures.count(), 0);
}

std::string test_name(const testing::TestParamInfo<P>& info) {
  return std::string(name(info.param));
}

INSTANTIATE_TEST_SUITE_P(Param, ParamRoundTrip, testing::ValuesIn(directional()), test_name);

std::vector<P> isotropic_3d() {
  std::vector<P> result;
  for (P p : directional()) {
    if (is_isotropic_3d(p)) result.push_back(p);
  }
  return result;
}

INSTANTIATE_TEST_SUITE_P(Param, ParamIsotropicRoundTrip, testing::ValuesIn(isotropic_3d()),
                         test_name);

TEST(ParamNames, EveryNameRoundTrips) {
  std::set<std::string> names;
  for (P p : all_parametrizations()) {
    const std::string_view n = name(p);
    EXPECT_TRUE(names.insert(std::string(n)).second) << n;
    EXPECT_EQ(parse_parametrization(n), p) << n;
  }
  EXPECT_EQ(names.size(), 28u);
  EXPECT_EQ(all_parametrizations().front(), P::kUnknownInput);
  EXPECT_EQ(all_parametrizations().back(), P::kCartesian);
}

TEST(ParamNames, ParseIsCaseInsensitive) {
  EXPECT_EQ(parse_parametrization("rusin_th_td_pd"), P::kRusinThTdPd);
  EXPECT_EQ(parse_parametrization("Rusin_Th_Td_Pd"), P::kRusinThTdPd);
  EXPECT_EQ(parse_parametrization("cartesian"), P::kCartesian);
  EXPECT_EQ(parse_parametrization("Isotropic_TL_TV_Proj_DPhi"), P::kIsotropicTlTvProjDphi);
}

TEST(ParamNames, UnknownAndAltasAliases) {
  EXPECT_EQ(parse_parametrization("UNKNOWN"), P::kUnknownInput);
  EXPECT_EQ(parse_parametrization("unknown_input"), P::kUnknownInput);
  // ALTA's name table writes SCHLICK_VK as SCHLICK_VH.
  EXPECT_EQ(parse_parametrization("SCHLICK_VH"), P::kSchlickVk);
  EXPECT_EQ(name(P::kSchlickVk), "SCHLICK_VK");
  EXPECT_EQ(name(P::kUnknownInput), "UNKNOWN_INPUT");
}

TEST(ParamNames, RejectsOtherNames) {
  for (const char* bad : {"", "RUSIN", "RUSIN_TH_TD_PD ", " CARTESIAN", "RUSIN_TH_TD_PD_",
                          "CARTESIAN6", "COS-TH", "UNKNOWN_"}) {
    EXPECT_EQ(parse_parametrization(bad), std::nullopt) << "'" << bad << "'";
  }
}

TEST(ParamDimension, MatchesAlta) {
  // ALTA's table (sources/core/params.cpp), then the five names ALTA
  // declares without a table entry, by their coordinate count.
  const std::vector<std::pair<std::string, int>> expected = {
      {"COS_TH", 1},
      {"COS_TK", 1},
      {"COS_TLV", 1},
      {"COS_TLR", 1},
      {"RUSIN_TH_TD", 2},
      {"COS_TH_TD", 2},
      {"ISOTROPIC_TV_PROJ_DPHI", 2},
      {"STARK_2D", 2},
      {"NEUMANN_2D", 2},
      {"RUSIN_TH_TD_PD", 3},
      {"ISOTROPIC_TV_TL_DPHI", 3},
      {"RUSIN_VH", 3},
      {"SCHLICK_VK", 3},
      {"ISOTROPIC_TL_TV_PROJ_DPHI", 3},
      {"SCHLICK_TL_TK_PROJ_DPHI", 3},
      {"RETRO_TL_TVL_PROJ_DPHI", 3},
      {"STARK_3D", 3},
      {"NEUMANN_3D", 3},
      {"RUSIN_TH_PH_TD_PD", 4},
      {"SPHERICAL_TL_PL_TV_PV", 4},
      {"STEREOGRAPHIC", 4},
      {"CARTESIAN", 6},
      {"RUSIN_TH_PH_TD", 3},
      {"RUSIN_VH_VD", 6},
      {"SCHLICK_TK_PK", 2},
      {"ISOTROPIC_TV_TL", 2},
      {"ISOTROPIC_TD_PD", 2},
  };
  EXPECT_EQ(expected.size(), directional().size());
  for (const auto& [n, dim] : expected) {
    const auto p = parse_parametrization(n);
    ASSERT_TRUE(p.has_value()) << n;
    EXPECT_EQ(dimension(*p), dim) << n;
    EXPECT_TRUE(is_directional(*p)) << n;
  }
  EXPECT_EQ(dimension(P::kUnknownInput), 0);
  EXPECT_FALSE(is_directional(P::kUnknownInput));
}

TEST(ParamConversion, UnknownInputThrows) {
  double c[6] = {0, 0, 1, 0, 0, 1};
  double d[6];
  EXPECT_THROW(to_cartesian(P::kUnknownInput, c, 1, d), DataError);
  EXPECT_THROW(from_cartesian(P::kUnknownInput, d, 1, c), DataError);
}

// Buffers filled with a byte pattern that no conversion writes (0xA5 in
// every byte, a tiny negative double): a conversion of zero samples must
// leave its output exactly as it was, and its input too. One sample, for
// contrast, writes exactly its own doubles and nothing after them, which
// shows that the comparison sees a write.
TEST(ParamConversion, ZeroSamplesTouchNothing) {
  constexpr unsigned char kSentinel = 0xA5;
  constexpr std::size_t kRoom = 2 * kCartesianDim;  // more than any dimension
  using Buffer = std::array<double, kRoom>;
  const auto sentinel_filled = [] {
    Buffer b;
    std::memset(b.data(), kSentinel, sizeof b);
    return b;
  };
  // Whether b holds the sentinel from index from on; how many of its first
  // n doubles no longer do.
  const auto untouched = [&](const Buffer& b, std::size_t from) {
    const Buffer s = sentinel_filled();
    return std::memcmp(b.data() + from, s.data() + from, (kRoom - from) * sizeof(double)) == 0;
  };
  const auto written = [&](const Buffer& b, std::size_t n) {
    const Buffer s = sentinel_filled();
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) count += std::memcmp(&b[i], &s[i], sizeof(double)) != 0;
    return count;
  };
  const Pair pair = make_pair(spherical(0.4, 0.3), spherical(0.7, 2.1));
  for (P p : directional()) {
    SCOPED_TRACE(std::string(name(p)));
    const auto dim = static_cast<std::size_t>(dimension(p));
    ASSERT_LE(dim, kRoom);

    Buffer in = sentinel_filled(), out = sentinel_filled();
    EXPECT_NO_THROW(to_cartesian(p, in.data(), 0, out.data()));
    EXPECT_TRUE(untouched(out, 0)) << "to_cartesian of 0 samples wrote its output";
    EXPECT_TRUE(untouched(in, 0)) << "to_cartesian of 0 samples wrote its input";
    EXPECT_NO_THROW(from_cartesian(p, in.data(), 0, out.data()));
    EXPECT_TRUE(untouched(out, 0)) << "from_cartesian of 0 samples wrote its output";
    EXPECT_TRUE(untouched(in, 0)) << "from_cartesian of 0 samples wrote its input";

    Buffer coords = sentinel_filled(), directions = sentinel_filled();
    from_cartesian(p, pair.data(), 1, coords.data());
    EXPECT_EQ(written(coords, dim), dim) << "from_cartesian of 1 sample left a coordinate";
    EXPECT_TRUE(untouched(coords, dim)) << "from_cartesian of 1 sample wrote past it";
    to_cartesian(p, coords.data(), 1, directions.data());
    EXPECT_EQ(written(directions, kCartesianDim), std::size_t{kCartesianDim})
        << "to_cartesian of 1 sample left a coordinate";
    EXPECT_TRUE(untouched(directions, kCartesianDim)) << "to_cartesian of 1 sample wrote past it";
  }
}

TEST(ParamConversion, CartesianIsCopiedUnchanged) {
  const std::vector<double> d = {0.1, 0.2, 0.3, 1, 2, 3};
  EXPECT_EQ(to_coordinates(P::kCartesian, d), d);
  EXPECT_EQ(to_directions(P::kCartesian, d), d);
}

// p -> q -> p through CARTESIAN between parametrizations that say the same:
// the full ones, and the isotropic 3-D ones for pairs above the horizon.
TEST(ParamConversion, BetweenParametrizations) {
  const std::vector<double> d = random_upper_directions(2000, 31);
  std::vector<P> full, isotropic;
  for (P p : directional()) {
    if (is_full(p)) full.push_back(p);
    if (is_isotropic_3d(p)) isotropic.push_back(p);
  }
  for (const auto& group : {full, isotropic}) {
    for (P p : group) {
      for (P q : group) {
        const std::vector<double> c = to_coordinates(p, d);
        const std::vector<double> back = convert(q, p, convert(p, q, c));
        Failures failures;
        const int dim = dimension(p);
        for (std::size_t i = 0; i < c.size(); ++i) {
          if (!(coordinate_error(p, static_cast<int>(i % dim), c[i], back[i]) <= kTolerance)) {
            failures.add(std::string(name(p)) + " -> " + std::string(name(q)) +
                         " -> back: " + describe(&c[i - i % dim], dim) +
                         " != " + describe(&back[i - i % dim], dim));
          }
        }
        EXPECT_EQ(failures.count(), 0) << name(p) << " via " << name(q);
      }
    }
  }
}

void expect_coordinates(P p, Pair pair, const std::vector<double>& expected) {
  const std::vector<double> c = to_coordinates(p, std::vector<double>(pair.begin(), pair.end()));
  ASSERT_EQ(c.size(), expected.size()) << name(p);
  for (std::size_t k = 0; k < c.size(); ++k) {
    EXPECT_LE(coordinate_error(p, static_cast<int>(k), c[k], expected[k]), 1e-12)
        << name(p) << " coordinate " << k << ": " << describe(c.data(), static_cast<int>(c.size()));
  }
}

void expect_directions(P p, const std::vector<double>& coords, Vec3 v, Vec3 l) {
  const std::vector<double> d = to_directions(p, coords);
  const Pair expected = make_pair(v, l);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(d[k], expected[k], 1e-12) << name(p) << " " << describe(d.data(), 6);
  }
}

TEST(ParamKnownValues, BothAlongTheNormal) {
  const Pair pair = make_pair({0, 0, 1}, {0, 0, 1});
  const std::vector<std::pair<P, std::vector<double>>> expected = {
      {P::kCosTh, {1}},
      {P::kCosTk, {1}},
      {P::kCosTlv, {1}},
      {P::kCosTlr, {1}},
      {P::kRusinThTd, {0, 0}},
      {P::kCosThTd, {1, 1}},
      {P::kIsotropicTvProjDphi, {0, 0}},
      {P::kStark2d, {0, 0}},
      {P::kNeumann2d, {0, 0}},
      {P::kRusinThTdPd, {0, 0, 0}},
      {P::kIsotropicTvTlDphi, {0, 0, 0}},
      {P::kRusinVh, {0, 0, 1}},
      {P::kSchlickVk, {0, 0, 1}},
      {P::kIsotropicTlTvProjDphi, {0, 0, 0}},
      {P::kSchlickTlTkProjDphi, {0, 0, 0}},
      {P::kRetroTlTvlProjDphi, {0, 0, 0}},
      {P::kStark3d, {0, 0, 0}},
      {P::kNeumann3d, {0, 0, 0}},
      {P::kRusinThPhTdPd, {0, 0, 0, 0}},
      {P::kRusinThPhTd, {0, 0, 0}},
      {P::kRusinVhVd, {0, 0, 1, 0, 0, 1}},
      {P::kSchlickTkPk, {0, 0}},
      {P::kIsotropicTvTl, {0, 0}},
      {P::kIsotropicTdPd, {0, 0}},
      {P::kSphericalTlPlTvPv, {0, 0, 0, 0}},
      {P::kStereographic, {0, 0, 0, 0}},
      {P::kCartesian, {0, 0, 1, 0, 0, 1}},
  };
  EXPECT_EQ(expected.size(), directional().size());
  for (const auto& [p, c] : expected) {
    expect_coordinates(p, pair, c);
    expect_directions(p, c, {0, 0, 1}, {0, 0, 1});
  }
}

// V along the normal, L at 60 degrees in the xz plane: H at 30 degrees, and
// V, the first vector, sits at phi_d = pi in H's frame.
TEST(ParamKnownValues, ViewAlongTheNormalLightAtSixtyDegrees) {
  const double r3 = std::sqrt(3.0);
  const Pair pair = make_pair({0, 0, 1}, {r3 / 2, 0, 0.5});
  const std::vector<std::pair<P, std::vector<double>>> expected = {
      {P::kCosTh, {r3 / 2}},
      {P::kCosTk, {r3 / 2}},
      {P::kCosTlv, {0.5}},
      {P::kCosTlr, {0.5}},
      {P::kRusinThTd, {kPi / 6, kPi / 6}},
      {P::kCosThTd, {r3 / 2, r3 / 2}},
      {P::kIsotropicTvProjDphi, {0, 0}},
      {P::kStark2d, {r3 / 4, 0.5}},
      {P::kNeumann2d, {r3 / 4, r3 / 4}},
      {P::kRusinThTdPd, {kPi / 6, kPi / 6, kPi}},
      {P::kIsotropicTvTlDphi, {0, kPi / 3, 0}},
      {P::kRusinVh, {0.5, 0, r3 / 2}},
      {P::kSchlickVk, {0.5, 0, r3 / 2}},
      {P::kIsotropicTlTvProjDphi, {kPi / 3, 0, 0}},
      {P::kSchlickTlTkProjDphi, {kPi / 3, -kPi / 6, 0}},
      {P::kRetroTlTvlProjDphi, {kPi / 3, kPi / 3, 0}},
      {P::kStark3d, {r3 / 4, 0.5, 0}},
      {P::kNeumann3d, {r3 / 4, r3 / 4, 0}},
      {P::kRusinThPhTdPd, {kPi / 6, 0, kPi / 6, kPi}},
      {P::kRusinThPhTd, {kPi / 6, 0, kPi / 6}},
      {P::kRusinVhVd, {0.5, 0, r3 / 2, -0.5, 0, r3 / 2}},
      {P::kSchlickTkPk, {kPi / 6, 0}},
      {P::kIsotropicTvTl, {0, kPi / 3}},
      {P::kIsotropicTdPd, {kPi / 6, kPi}},
      {P::kSphericalTlPlTvPv, {kPi / 3, 0, 0, 0}},
      {P::kStereographic, {0, 0, 1 / r3, 0}},
      {P::kCartesian, {0, 0, 1, r3 / 2, 0, 0.5}},
  };
  EXPECT_EQ(expected.size(), directional().size());
  for (const auto& [p, c] : expected) expect_coordinates(p, pair, c);
}

// The same pair turned by 90 degrees: phi_h = pi/2 (ALTA computes
// atan2(H.x, H.y) here, which says 0).
TEST(ParamKnownValues, HalfVectorAzimuth) {
  const double r3 = std::sqrt(3.0);
  const Pair pair = make_pair({0, 0, 1}, {0, r3 / 2, 0.5});
  expect_coordinates(P::kRusinThPhTdPd, pair, {kPi / 6, kPi / 2, kPi / 6, kPi});
  expect_coordinates(P::kRusinThTdPd, pair, {kPi / 6, kPi / 6, kPi});
  expect_coordinates(P::kSphericalTlPlTvPv, pair, {kPi / 3, kPi / 2, 0, 0});
  expect_coordinates(P::kRusinVh, pair, {0, 0.5, r3 / 2});
  expect_directions(P::kRusinThPhTdPd, {kPi / 6, kPi / 2, kPi / 6, kPi}, {0, 0, 1},
                    {0, r3 / 2, 0.5});
}

TEST(ParamKnownValues, HalfVectorOfNormalAndTangent) {
  const double s = std::sqrt(0.5);
  const Pair pair = make_pair({1, 0, 0}, {0, 0, 1});
  expect_coordinates(P::kRusinVh, pair, {s, 0, s});
  expect_coordinates(P::kCosTh, pair, {s});
  expect_coordinates(P::kRusinThPhTdPd, pair, {kPi / 4, 0, kPi / 4, 0});
  expect_coordinates(P::kCosThTd, pair, {s, s});
}

// ALTA's own test: when V = L = H, theta_h and phi_h are those of V, and
// theta_d = phi_d = 0.
TEST(ParamKnownValues, RetroReflectionGivesTheHalfVector) {
  for (int theta_deg = 0; theta_deg <= 90; theta_deg += 10) {
    for (int phi_deg = -180; phi_deg < 180; phi_deg += 10) {
      if (theta_deg == 0 && phi_deg != 0) continue;
      const double theta = theta_deg * kPi / 180, phi = phi_deg * kPi / 180;
      const Vec3 v = spherical(theta, phi);
      const Pair pair = make_pair(v, v);
      expect_coordinates(P::kRusinThPhTdPd, pair, {theta, phi, 0, 0});
      expect_coordinates(P::kRusinThTdPd, pair, {theta, 0, 0});
      expect_coordinates(P::kRusinThTd, pair, {theta, 0});
      expect_coordinates(P::kRusinVh, pair, {v.x, v.y, v.z});
      expect_coordinates(P::kCosTk, pair, {1});
      expect_coordinates(P::kCosTlv, pair, {1});
      expect_coordinates(P::kRetroTlTvlProjDphi, pair, {theta, 0, 0});
      expect_coordinates(P::kIsotropicTlTvProjDphi, pair, {theta, theta, 0});
      expect_coordinates(P::kSchlickTlTkProjDphi, pair, {theta, 0, 0});
    }
  }
}

TEST(ParamKnownValues, MirrorConfiguration) {
  const double r3 = std::sqrt(3.0);
  const Pair pair = make_pair({r3 / 2, 0, 0.5}, {-r3 / 2, 0, 0.5});
  expect_coordinates(P::kRusinThTdPd, pair, {0, kPi / 3, 0});
  expect_coordinates(P::kCosTh, pair, {1});
  expect_coordinates(P::kCosTlv, pair, {-0.5});
  expect_coordinates(P::kCosTlr, pair, {1});
  expect_coordinates(P::kCosTk, pair, {0.5});
  expect_coordinates(P::kIsotropicTvTlDphi, pair, {kPi / 3, kPi / 3, kPi});
  expect_coordinates(P::kIsotropicTdPd, pair, {kPi / 3, 0});
}

// V = -L on the horizon: every vector perpendicular to V bisects them; the
// normal is taken.
TEST(ParamKnownValues, OppositeOnTheHorizon) {
  const Pair pair = make_pair({0, 1, 0}, {0, -1, 0});
  expect_coordinates(P::kRusinThPhTdPd, pair, {0, 0, kPi / 2, kPi / 2});
  expect_coordinates(P::kRusinVh, pair, {0, 0, 1});
  expect_coordinates(P::kCosTh, pair, {1});
  expect_coordinates(P::kCosTlv, pair, {-1});
  expect_coordinates(P::kRetroTlTvlProjDphi, pair, {kPi / 2, kPi, 0});
  expect_directions(P::kRusinThPhTdPd, {0, 0, kPi / 2, kPi / 2}, {0, 1, 0}, {0, -1, 0});
}

// Retro-reflection on the horizon: the back vector of V and mirrored L is
// undefined there too; the normal is taken, as at any other retro-reflection.
TEST(ParamKnownValues, RetroReflectionOnTheHorizon) {
  const Pair pair = make_pair({0, 1, 0}, {0, 1, 0});
  expect_coordinates(P::kCosTk, pair, {1});
  expect_coordinates(P::kSchlickVk, pair, {0, 0, 1});
  expect_coordinates(P::kSchlickTkPk, pair, {0, 0});
  expect_coordinates(P::kCosTlr, pair, {-1});
  expect_coordinates(P::kRetroTlTvlProjDphi, pair, {kPi / 2, 0, 0});
}

TEST(ParamKnownValues, CanonicalPairsOfReducedParametrizations) {
  const double r3 = std::sqrt(3.0);
  const double s = std::sqrt(0.5);
  // MERL's cell theta_h = 0, theta_d = 30 deg, phi_d = 90 deg.
  expect_directions(P::kRusinThTdPd, {0, kPi / 6, kPi / 2}, {0, 0.5, r3 / 2}, {0, -0.5, r3 / 2});
  expect_directions(P::kRusinThTdPd, {kPi / 6, 0, 1.0}, {0.5, 0, r3 / 2}, {0.5, 0, r3 / 2});
  // phi_d dropped as pi/2: V and L symmetric about the xz plane.
  expect_directions(P::kRusinThTd, {kPi / 4, kPi / 4}, {0.5, s, 0.5}, {0.5, -s, 0.5});
  expect_directions(P::kCosTh, {r3 / 2}, {0.5, 0, r3 / 2}, {0.5, 0, r3 / 2});
  expect_directions(P::kCosTk, {0.5}, {r3 / 2, 0, 0.5}, {-r3 / 2, 0, 0.5});
  expect_directions(P::kCosTlv, {0}, {s, 0, s}, {-s, 0, s});
  expect_directions(P::kCosTlr, {0}, {s, 0, s}, {s, 0, s});
  expect_directions(P::kIsotropicTvTlDphi, {kPi / 4, kPi / 3, kPi / 2}, {s, 0, s},
                    {0, r3 / 2, 0.5});
  expect_directions(P::kIsotropicTvTl, {kPi / 4, kPi / 3}, {s, 0, s}, {-r3 / 2, 0, 0.5});
  expect_directions(P::kIsotropicTdPd, {kPi / 3, 0}, {r3 / 2, 0, 0.5}, {-r3 / 2, 0, 0.5});
  // The retro-reflection peak of CEA's gray tape, and its mirror direction.
  expect_directions(P::kIsotropicTlTvProjDphi, {kPi / 6, kPi / 6, 0}, {0.5, 0, r3 / 2},
                    {0.5, 0, r3 / 2});
  expect_directions(P::kIsotropicTlTvProjDphi, {kPi / 6, -kPi / 6, 0}, {-0.5, 0, r3 / 2},
                    {0.5, 0, r3 / 2});
  expect_directions(P::kIsotropicTvProjDphi, {0, kPi / 6}, {0, 0.5, r3 / 2}, {0, 0, 1});
  expect_directions(P::kRusinVh, {0, 0, 2}, {0, 0, 1}, {0, 0, 1});
  expect_directions(P::kSchlickVk, {0.5, 0, r3 / 2}, {-0.5, 0, r3 / 2}, {0.5, 0, r3 / 2});
  expect_directions(P::kNeumann2d, {0.5, 0.5}, {0.5, 0.5, s}, {0.5, -0.5, s});
  expect_directions(P::kStark2d, {0.5, 0.5}, {0.5, -0.5, s}, {0.5, 0.5, s});
}

// ALTA's STEREOGRAPHIC inverse adds instead of scaling; this one is the
// projection's true inverse.
TEST(ParamKnownValues, Stereographic) {
  expect_directions(P::kStereographic, {0.5, 0, 0, 0.5}, {0.8, 0, 0.6}, {0, 0.8, 0.6});
  expect_directions(P::kStereographic, {1, 0, 0, -1}, {1, 0, 0}, {0, -1, 0});
  expect_coordinates(P::kStereographic, make_pair({0.8, 0, 0.6}, {0, 0.8, 0.6}), {0.5, 0, 0, 0.5});
}

// SPHERICAL_TL_PL_TV_PV against the textbook formula, for small angles,
// large ones, and multiples of pi/2 (and so the V-first order of CARTESIAN).
TEST(ParamKnownValues, SphericalMatchesTheLibrarysTrigonometry) {
  Sampler s(5);
  std::vector<double> c;
  for (int i = 0; i < 100000; ++i) {
    const double scale = std::pow(10.0, s.uniform(-12, 7));
    c.insert(c.end(), {s.uniform(-scale, scale), s.uniform(-scale, scale), s.uniform(-4, 4),
                       s.uniform(-1e6, 1e6)});
  }
  for (int k = -64; k <= 64; ++k) c.insert(c.end(), {k * kPi / 2, -k * kPi / 4, k * kPi / 2, 0});
  const std::vector<double> d = to_directions(P::kSphericalTlPlTvPv, c);
  Failures failures;
  for (std::size_t i = 0; i < c.size() / 4; ++i) {
    const Vec3 l = spherical(c[4 * i], c[4 * i + 1]);
    const Vec3 v = spherical(c[4 * i + 2], c[4 * i + 3]);
    const Pair expected = make_pair(v, l);
    for (int k = 0; k < 6; ++k) {
      if (!(std::abs(d[6 * i + k] - expected[k]) <= 1e-15)) {
        failures.add(describe(&c[4 * i], 4) + " -> " + describe(&d[6 * i], 6) +
                     " != " + describe(expected.data(), 6));
      }
    }
  }
  EXPECT_EQ(failures.count(), 0);
}

TEST(ParamKnownValues, RetroAngleAtTheLight) {
  const double s = std::sqrt(0.5);
  // L at 45 degrees, V along the normal: V lies toward the normal from L.
  expect_coordinates(P::kRetroTlTvlProjDphi, make_pair({0, 0, 1}, {s, 0, s}),
                     {kPi / 4, kPi / 4, 0});
  // V beyond L, away from the normal: psi = pi.
  expect_coordinates(P::kRetroTlTvlProjDphi, make_pair({1, 0, 0}, {s, 0, s}),
                     {kPi / 4, -kPi / 4, 0});
  // V across, on the -y side of L's plane: psi = pi/2.
  expect_directions(P::kRetroTlTvlProjDphi, {kPi / 2, 0, kPi / 2}, {0, -1, 0}, {1, 0, 0});
}

// MERL's bins, converted RUSIN_TH_TD_PD -> directions -> RUSIN_TH_TD_PD,
// come back exact, below the horizon too. At theta_d = 0 phi_d says nothing
// (V = L) and comes back 0.
TEST(ParamMerl, EveryBinRoundTrips) {
  Failures failures;
  int below_horizon = 0;
  for (int i = 0; i <= 90; ++i) {  // and theta_h = pi/2, beyond MERL's bins
    const double theta_h = (i / 90.0) * (i / 90.0) * kPi / 2;
    std::vector<double> c;
    for (int j = 0; j < 90; ++j) {
      for (int k = 0; k < 360; ++k) {  // phi_d over [0, 2 pi), not just [0, pi)
        c.insert(c.end(), {theta_h, j * kPi / 180, k * kPi / 180});
      }
    }
    const std::vector<double> d = to_directions(P::kRusinThTdPd, c);
    const std::vector<double> c2 = to_coordinates(P::kRusinThTdPd, d);
    check_unit_and_finite(d, failures, "to_cartesian");
    for (std::size_t s = 0; s < c.size(); s += 3) {
      const double* pair = &d[s / 3 * kCartesianDim];
      if (pair[2] < 0 || pair[5] < 0) ++below_horizon;
      const bool retro = c[s + 1] == 0;
      const double expected_phi_d = retro ? 0.0 : c[s + 2];
      if (!(std::abs(c2[s] - c[s]) <= 1e-12 && std::abs(c2[s + 1] - c[s + 1]) <= 1e-12 &&
            coordinate_error(P::kRusinThTdPd, 2, c2[s + 2], expected_phi_d) <= 1e-12)) {
        failures.add(describe(&c[s], 3) + " -> " + describe(&c2[s], 3));
      }
    }
  }
  EXPECT_EQ(failures.count(), 0);
  EXPECT_GT(below_horizon, 0);  // the grid does reach below the horizon
}

}  // namespace
}  // namespace alta::param
