// Every model component: exact derivatives (its Jets agree with central
// finite differences of its double evaluation, the check ALTA's hand-written
// Jacobians fail), values equal to the Jets' value parts bit for bit, finite
// and non-negative values, reciprocity, values worked out by hand, and use
// through Model::parse.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/model/component.h"
#include "alta/model/geometry.h"
#include "alta/model/model.h"

namespace alta::model {
namespace {

constexpr double kPi = std::numbers::pi;
using Jet = Jet16;  // wide enough for every component's parameters

// Components whose values may be negative inside their bounds: sgd's
// Fresnel term f0 - f1 cos th_d + ... is negative where f1 > 0 outweighs
// the rest, as the published formula allows.
const std::set<std::string> kMayBeNegative = {"sgd"};

// Components that are not reciprocal, f(V, L) != f(L, V). Every one of
// alta's is reciprocal (ALTA's and the papers' formulas are symmetric in
// V and L); the set stays to say so.
const std::set<std::string> kNotReciprocal = {};

const Component& component(const std::string& name) {
  const Component* c = find_component(name);
  if (!c) throw std::runtime_error("no component " + name);
  return *c;
}

Geometry from_vectors(const std::array<double, 3>& v, const std::array<double, 3>& l) {
  const double d[6] = {v[0], v[1], v[2], l[0], l[1], l[2]};
  return Geometry::from_cartesian(d);
}

std::array<double, 3> direction(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

std::array<double, 3> normalized(std::array<double, 3> a) {
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {a[0] / n, a[1] / n, a[2] / n};
}

// A random pair of upper-hemisphere directions with z > 0.05: a third of
// them anywhere, a third near the mirror configuration (where specular
// lobes are large), a third near retro-reflection (for the retro lobes).
Geometry random_geometry(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  auto upper = [&] {
    const double z = 0.05 + 0.95 * u(rng), phi = 2 * kPi * u(rng), r = std::sqrt(1 - z * z);
    return std::array<double, 3>{r * std::cos(phi), r * std::sin(phi), z};
  };
  const std::array<double, 3> v = upper();
  std::array<double, 3> l;
  const double kind = u(rng);
  if (kind < 1.0 / 3) {
    l = upper();
  } else {
    const double spread = 0.3 * u(rng);
    const std::array<double, 3> base =
        kind < 2.0 / 3 ? std::array<double, 3>{-v[0], -v[1], v[2]} : v;
    do {
      l = normalized({base[0] + spread * (u(rng) - 0.5), base[1] + spread * (u(rng) - 0.5),
                      base[2] + spread * (u(rng) - 0.5)});
    } while (!(l[2] > 0.05));
  }
  return from_vectors(v, l);
}

Geometry swapped(const Geometry& g) {
  const double d[6] = {g.L[0], g.L[1], g.L[2], g.V[0], g.V[1], g.V[2]};
  return Geometry::from_cartesian(d);
}

struct Range {
  double lo, hi;
};

// Where a parameter is drawn from: around its initial value (a quarter to
// four times it) within the bounds, or, for the wide draws, across finite
// bounds (else a hundredth to a hundred times the initial value). Draws
// stay 1% of the range inside it, so that finite differences stay inside
// the bounds.
Range draw_range(const ParameterInfo& p, bool wide) {
  const double x0 = p.initial;
  double lo, hi;
  if (wide && std::isfinite(p.lower) && std::isfinite(p.upper)) {
    lo = p.lower;
    hi = p.upper;
  } else {
    const double f = wide ? 100.0 : 4.0;
    if (x0 > 0) {
      lo = x0 / f;
      hi = x0 * f;
    } else if (x0 < 0) {
      lo = x0 * f;
      hi = x0 / f;
    } else {
      lo = -1;
      hi = 1;
    }
    lo = std::max(lo, p.lower);
    hi = std::min(hi, p.upper);
  }
  const double margin = 0.01 * (hi - lo);
  return {lo + margin, hi - margin};
}

std::vector<double> random_parameters(const Component& c, std::mt19937_64& rng, bool wide) {
  std::vector<double> x;
  for (const auto& p : c.info().parameters) {
    const Range r = draw_range(p, wide);
    x.push_back(std::uniform_real_distribution<double>(r.lo, r.hi)(rng));
  }
  return x;
}

std::vector<double> initial_parameters(const Component& c) {
  std::vector<double> x;
  for (const auto& p : c.info().parameters) x.push_back(p.initial);
  return x;
}

double value(const Component& c, std::vector<double> x, const Geometry& g) {
  return c.evaluate(x.data(), g);
}

Jet jet_value(const Component& c, const std::vector<double>& x, const Geometry& g) {
  std::array<Jet, kMaxComponentParameters> p;
  for (std::size_t k = 0; k < x.size(); ++k) p[k] = Jet(x[k], static_cast<int>(k));
  return c.evaluate(p.data(), g);
}

// The central difference of f along parameter k with step h; the step
// actually taken is (x + h) - (x - h) as rounded.
double central_difference(const Component& c, const std::vector<double>& x, std::size_t k, double h,
                          const Geometry& g, double* f_max) {
  std::vector<double> xp = x, xm = x;
  xp[k] = x[k] + h;
  xm[k] = x[k] - h;
  const double fp = value(c, xp, g), fm = value(c, xm, g);
  *f_max = std::max({*f_max, std::abs(fp), std::abs(fm)});
  return (fp - fm) / (xp[k] - xm[k]);
}

struct DerivativeStats {
  int checks = 0;
  int kinks = 0;  // points where the function is not smooth within the step
};

// Compares every partial derivative of c at (x, g) with finite differences
// (Richardson-extrapolated central differences, relative step 1e-6).
void check_derivatives(const Component& c, const std::vector<double>& x, const Geometry& g,
                       DerivativeStats& stats, bool wide) {
  const auto& params = c.info().parameters;
  const Jet j = jet_value(c, x, g);
  const double f = value(c, x, g);
  const std::string where = c.info().name + " at V = (" + std::to_string(g.V[0]) + ", " +
                            std::to_string(g.V[1]) + ", " + std::to_string(g.V[2]) + "), L = (" +
                            std::to_string(g.L[0]) + ", " + std::to_string(g.L[1]) + ", " +
                            std::to_string(g.L[2]) + ")";
  ASSERT_TRUE(std::isfinite(f)) << where;
  ASSERT_EQ(f, j.a) << where << ": the double value differs from the Jet's";
  for (std::size_t k = 0; k < params.size(); ++k) {
    const Range r = draw_range(params[k], wide);
    const double h = 1e-6 * std::max(std::abs(x[k]), 1e-3 * (r.hi - r.lo));
    double f_max = std::abs(f);
    const double d1 = central_difference(c, x, k, h, g, &f_max);
    const double d2 = central_difference(c, x, k, 0.5 * h, g, &f_max);
    const double fd = (4.0 * d2 - d1) / 3.0;
    const double jd = j.v[static_cast<int>(k)];
    ASSERT_TRUE(std::isfinite(jd)) << where << ": d/d" << params[k].name << " is " << jd;
    // Rounding in f(x +- h) is a few ulps of f: allow 1e-11 f / h.
    const double tol = 1e-5 * std::max(std::abs(jd), std::abs(fd)) + 1e-11 * f_max / h + 1e-300;
    ++stats.checks;
    if (std::abs(jd - fd) <= tol) continue;
    // Two steps that disagree with each other say the function has a kink
    // (a clamp, a min, a branch) within the step: not a wrong derivative.
    if (std::abs(d1 - d2) > 1e-4 * std::max(std::abs(d1), std::abs(d2))) {
      ++stats.kinks;
      continue;
    }
    ADD_FAILURE() << where << ": d/d" << params[k].name << " = " << jd
                  << " but finite differences give " << fd << " (parameters:" <<
        [&] {
          std::string s;
          for (std::size_t i = 0; i < x.size(); ++i)
            s += " " + params[i].name + "=" + std::to_string(x[i]);
          return s;
        }() << ")";
  }
}

std::vector<std::string> component_names() {
  std::vector<std::string> names;
  for (const Component* c : all_components()) names.push_back(c->info().name);
  return names;
}

class ModelComponentEach : public ::testing::TestWithParam<std::string> {};

TEST_P(ModelComponentEach, DerivativesAgreeWithFiniteDifferences) {
  const Component& c = component(GetParam());
  std::mt19937_64 rng(std::hash<std::string>{}(GetParam()));
  DerivativeStats stats;
  for (int trial = 0; trial < 600; ++trial) {
    const bool wide = trial % 2 == 1;
    const Geometry g = random_geometry(rng);
    check_derivatives(c, random_parameters(c, rng, wide), g, stats, wide);
    if (HasFatalFailure() || HasNonfatalFailure()) return;
  }
  // The initial values, which every fit starts from.
  for (int trial = 0; trial < 100; ++trial)
    check_derivatives(c, initial_parameters(c), random_geometry(rng), stats, false);
  EXPECT_LE(stats.kinks, stats.checks / 100 + 1)
      << stats.kinks << " of " << stats.checks << " checks fell on kinks";
}

TEST_P(ModelComponentEach, ValuesAreFiniteAndNonNegative) {
  const Component& c = component(GetParam());
  std::mt19937_64 rng(7 + std::hash<std::string>{}(GetParam()));
  for (int trial = 0; trial < 2000; ++trial) {
    const Geometry g = random_geometry(rng);
    const auto x = random_parameters(c, rng, trial % 2 == 1);
    const double f = value(c, x, g);
    ASSERT_TRUE(std::isfinite(f)) << GetParam();
    if (!kMayBeNegative.count(GetParam())) {
      ASSERT_GE(f, 0.0) << GetParam();
    }
  }
  // sgd is non-negative wherever its Fresnel term is, e.g. at f1 <= 0.
  if (GetParam() == "sgd") {
    auto x = initial_parameters(c);
    for (int trial = 0; trial < 2000; ++trial) {
      x[5] = -std::uniform_real_distribution<double>(0, 1)(rng);
      EXPECT_GE(value(c, x, random_geometry(rng)), 0.0);
    }
  }
}

TEST_P(ModelComponentEach, Reciprocity) {
  const Component& c = component(GetParam());
  std::mt19937_64 rng(11 + std::hash<std::string>{}(GetParam()));
  for (int trial = 0; trial < 2000; ++trial) {
    const Geometry g = random_geometry(rng);
    const auto x = random_parameters(c, rng, trial % 2 == 1);
    const double f = value(c, x, g), r = value(c, x, swapped(g));
    // Only rounding differs: V.H and L.H are computed from different vectors.
    const bool equal = std::abs(f - r) <= 1e-9 * std::max(std::abs(f), std::abs(r)) + 1e-300;
    if (kNotReciprocal.count(GetParam())) continue;
    ASSERT_TRUE(equal) << GetParam() << ": f(V, L) = " << f << ", f(L, V) = " << r;
  }
}

// Lobes that test only their own cosines, as ALTA's do; every other lobe
// is 0 when V or L is below the horizon.
const std::set<std::string> kOwnCosinesOnly = {
    "lambert",   "beckmann",        "blinn",       "blinn-phong-normalized",
    "lafortune", "lafortune-aniso", "retro-blinn", "retro-beckmann"};

TEST_P(ModelComponentEach, BelowTheHorizon) {
  const Component& c = component(GetParam());
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 400; ++trial) {
    Geometry g = random_geometry(rng);
    const double flip = trial % 2 ? -1.0 : 1.0;
    const double d[6] = {g.V[0], g.V[1], flip * g.V[2], g.L[0], g.L[1], -flip * g.L[2]};
    g = Geometry::from_cartesian(d);
    const auto x = random_parameters(c, rng, false);
    const double f = value(c, x, g);
    ASSERT_TRUE(std::isfinite(f)) << GetParam();
    const Jet j = jet_value(c, x, g);
    ASSERT_EQ(f, j.a) << GetParam();
    for (int k = 0; k < static_cast<int>(x.size()); ++k) ASSERT_TRUE(std::isfinite(j.v[k]));
    if (c.info().kind == ComponentKind::kLobe && !kOwnCosinesOnly.count(GetParam())) {
      EXPECT_EQ(f, 0.0) << GetParam();
    }
  }
}

TEST_P(ModelComponentEach, ScaledByFirstIsTrue) {
  // scaled_by_first claims f(p) = p[0] f(1, p[1], ...): the model then
  // evaluates the shape once per sample for all channels.
  const Component& c = component(GetParam());
  if (!c.info().scaled_by_first) GTEST_SKIP();
  std::mt19937_64 rng(19);
  for (int trial = 0; trial < 500; ++trial) {
    const Geometry g = random_geometry(rng);
    auto x = random_parameters(c, rng, trial % 2 == 1);
    const double f = value(c, x, g);
    const double scale = x[0];
    x[0] = 1.0;
    const double shape = value(c, x, g);
    EXPECT_NEAR(f, scale * shape, 1e-14 * std::abs(f) + 1e-300) << GetParam();
  }
}

TEST_P(ModelComponentEach, DescribesItself) {
  const ComponentInfo& info = component(GetParam()).info();
  EXPECT_EQ(info.name, GetParam());
  EXPECT_FALSE(info.formula.empty());
  EXPECT_LE(info.parameters.size(), static_cast<std::size_t>(kMaxComponentParameters));
  EXPECT_EQ(find_component(info.name), &component(GetParam()));
  std::set<std::string> seen;
  for (const auto& p : info.parameters) {
    EXPECT_TRUE(seen.insert(p.name).second) << "two parameters named " << p.name;
    EXPECT_LE(p.lower, p.initial) << p.name;
    EXPECT_LE(p.initial, p.upper) << p.name;
    EXPECT_LT(p.lower, p.upper) << p.name;
    EXPECT_FALSE(p.description.empty()) << p.name;
  }
}

TEST_P(ModelComponentEach, WorksThroughModelParse) {
  const Component& c = component(GetParam());
  const bool lobe = c.info().kind == ComponentKind::kLobe;
  const std::string expression = lobe ? GetParam() : "ggx*" + GetParam();
  const Model m = Model::parse(expression, 3);
  ASSERT_EQ(m.terms().size(), 1u);
  std::size_t expected_free = 0;
  for (const auto& f : m.terms()[0].factors)
    for (const auto& p : f.component->info().parameters) expected_free += p.per_channel ? 3 : 1;
  EXPECT_EQ(static_cast<std::size_t>(m.free_count()), expected_free);
  const Geometry g = from_vectors(direction(0.4, 0.3), direction(0.5, 0.3 + kPi));
  double out[3];
  m.evaluate(g, out);
  const double alone = value(c, initial_parameters(c), g);
  const double ggx = lobe ? 1.0 : value(component("ggx"), initial_parameters(component("ggx")), g);
  for (double v : out) EXPECT_DOUBLE_EQ(v, alone * ggx);
  if (!lobe) {
    EXPECT_THROW(Model::parse(GetParam(), 3), UsageError);
  }
}

INSTANTIATE_TEST_SUITE_P(ModelComponent, ModelComponentEach, ::testing::ValuesIn(component_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string s = info.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

TEST(ModelComponentRegistry, HasEveryComponent) {
  const std::vector<std::string> lobes = {"abc",
                                          "ashikhmin-shirley",
                                          "ashikhmin-shirley-aniso",
                                          "beckmann",
                                          "blinn",
                                          "blinn-phong-normalized",
                                          "cook-torrance",
                                          "disney",
                                          "ggx",
                                          "ggx-aniso",
                                          "lafortune",
                                          "lafortune-aniso",
                                          "lambert",
                                          "retro-beckmann",
                                          "retro-blinn",
                                          "sgd",
                                          "ward",
                                          "ward-duer",
                                          "ward-duer-iso",
                                          "ward-iso"};
  const std::vector<std::string> factors = {
      "fresnel", "retro-schlick", "schlick", "smith-beckmann", "smith-ggx", "v-cavity", "walter"};
  for (const auto& n : lobes) {
    ASSERT_NE(find_component(n), nullptr) << n;
    EXPECT_EQ(find_component(n)->info().kind, ComponentKind::kLobe) << n;
  }
  for (const auto& n : factors) {
    ASSERT_NE(find_component(n), nullptr) << n;
    EXPECT_EQ(find_component(n)->info().kind, ComponentKind::kFactor) << n;
  }
  EXPECT_EQ(all_components().size(), lobes.size() + factors.size());
  auto names = component_names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(find_component("GGX"), find_component("ggx"));
  EXPECT_EQ(find_component("phong"), nullptr);
}

// --- values worked out by hand ---------------------------------------------

// Equal within rounding: 1e-13 relative.
#define EXPECT_CLOSE(a, b)                                             \
  do {                                                                 \
    const double a_ = (a), b_ = (b);                                   \
    EXPECT_NEAR(a_, b_, 1e-13 * std::max(std::abs(a_), std::abs(b_))); \
  } while (0)

double at(const std::string& name, std::vector<double> x, const Geometry& g) {
  return value(component(name), std::move(x), g);
}

TEST(ModelComponentValues, AtNormalIncidence) {
  const Geometry g = from_vectors({0, 0, 1}, {0, 0, 1});
  EXPECT_CLOSE(at("lambert", {0.7}, g), 0.7 / kPi);
  EXPECT_CLOSE(at("beckmann", {0.8, 0.3}, g), 0.8 / (4 * kPi * 0.09));
  EXPECT_CLOSE(at("ggx", {0.8, 0.3}, g), 0.8 / (kPi * 0.09) / 4);
  EXPECT_CLOSE(at("ggx-aniso", {0.8, 0.2, 0.4}, g), 0.8 / (kPi * 0.2 * 0.4) / 4);
  EXPECT_CLOSE(at("schlick", {0.3}, g), 0.3);
  EXPECT_NEAR(at("fresnel", {1.5}, g), 0.04, 1e-15);
  EXPECT_CLOSE(at("fresnel", {2.5}, g), (1.5 / 3.5) * (1.5 / 3.5));
  EXPECT_CLOSE(at("blinn", {0.6, 50}, g), 0.6);
  EXPECT_CLOSE(at("blinn-phong-normalized", {0.6, 50}, g), 0.6 * 52 / (2 * kPi));
  EXPECT_CLOSE(at("ward", {0.3, 0.1, 0.2}, g), 0.3 / (4 * kPi * 0.1 * 0.2));
  EXPECT_CLOSE(at("ward-iso", {0.3, 0.1}, g), 0.3 / (4 * kPi * 0.01));
  EXPECT_CLOSE(at("ward-duer", {0.3, 0.1, 0.2}, g), 0.3 / (4 * kPi * 0.1 * 0.2));
  EXPECT_CLOSE(at("ward-duer-iso", {0.3, 0.1}, g), 0.3 / (4 * kPi * 0.01));
  EXPECT_CLOSE(at("cook-torrance", {0.5, 0.2, 0.1}, g), 0.5 * 0.2 / (kPi * kPi * 0.01));
  EXPECT_CLOSE(at("abc", {2.0, 100, 1.5, 1.5}, g), 0.04 * 2.0 / kPi);
  EXPECT_CLOSE(at("ashikhmin-shirley", {0.5, 0.3, 40}, g), 0.5 * 41 / (8 * kPi) * 0.3);
  EXPECT_CLOSE(at("ashikhmin-shirley-aniso", {0.5, 0.3, 40, 90}, g),
               0.5 * std::sqrt(41.0 * 91.0) / (8 * kPi) * 0.3);
  EXPECT_CLOSE(at("lafortune", {2.0, -1.0, 0.9, 10}, g), 2.0 * std::pow(0.9, 10));
  EXPECT_CLOSE(at("lafortune-aniso", {2.0, -1.0, -0.5, 0.9, 10}, g), 2.0 * std::pow(0.9, 10));
  EXPECT_CLOSE(at("smith-beckmann", {0.3}, g), 1.0);
  EXPECT_CLOSE(at("smith-ggx", {0.3}, g), 1.0);
  EXPECT_CLOSE(at("walter", {0.3}, g), 1.0);
  EXPECT_CLOSE(at("v-cavity", {}, g), 1.0);
  EXPECT_CLOSE(at("retro-blinn", {0.7, 30}, g), 0.7);
  EXPECT_CLOSE(at("retro-beckmann", {0.8, 0.3}, g), 0.8 / (4 * kPi * 0.09));
  EXPECT_CLOSE(at("retro-schlick", {0.3}, g), 0.3);
  // disney, dielectric, no sheen or clearcoat: the diffuse colour plus the
  // GGX peak with F0 = 0.08 specular, Ds = 1 / (pi r^4), Gs = 1/4.
  const double b = 0.6, s = 0.5, r = 0.4;
  EXPECT_CLOSE(at("disney", {b, 0, 0, s, r, 0, 0, 0, 1}, g),
               std::pow(b, 2.2) / kPi + 0.08 * s / (4 * kPi * std::pow(r, 4)));
  // sgd: th_h = 0, so x = alpha; F = f0 - f1; G = 1 (0 < theta0).
  const double rho = 0.2, alpha = 0.05, p = 0.6, kap = 40, f0 = 0.1, f1 = 0.02;
  EXPECT_CLOSE(at("sgd", {rho, alpha, p, kap, f0, f1, 2, 1e-7, 25, 0.3}, g),
               rho * (f0 - f1) * kap * std::exp(-alpha) / (kPi * std::pow(alpha, p)) / kPi);
}

TEST(ModelComponentValues, AwayFromTheNormal) {
  // V at 60 degrees, L its mirror image: H = N, v.h = cos 60 = 1/2.
  const Geometry mirror = from_vectors(direction(kPi / 3, 0.2), direction(kPi / 3, 0.2 + kPi));
  EXPECT_NEAR(mirror.v_dot_h, 0.5, 1e-15);
  EXPECT_NEAR(at("schlick", {0.2}, mirror), 0.2 + 0.8 / 32, 1e-15);
  // Fresnel from Snell's law: Rs, Rp at 60 degrees into eta = 1.5.
  const double ci = 0.5, si = std::sqrt(0.75), st = si / 1.5, ct = std::sqrt(1 - st * st);
  const double rs = std::pow((ci - 1.5 * ct) / (ci + 1.5 * ct), 2);
  const double rp = std::pow((1.5 * ci - ct) / (1.5 * ci + ct), 2);
  EXPECT_NEAR(at("fresnel", {1.5}, mirror), 0.5 * (rs + rp), 1e-15);
  EXPECT_NEAR(at("fresnel", {1.5}, mirror), 0.0891867, 1e-7);  // textbook value
  // Lobes at H = N keep their peak values divided by the cosines.
  EXPECT_NEAR(at("ggx", {0.8, 0.3}, mirror), 0.8 / (kPi * 0.09) / (4 * 0.25), 1e-13);
  EXPECT_NEAR(at("ward", {0.3, 0.1, 0.2}, mirror), 0.3 / (4 * kPi * 0.02 * 0.5), 1e-13);
  EXPECT_NEAR(at("ward-duer", {0.3, 0.1, 0.2}, mirror), 0.3 / (4 * kPi * 0.02 * 0.25), 1e-13);
  // Smith GGX at 60 degrees: tan^2 = 3.
  const double a = 0.5, g1 = 2 / (1 + std::sqrt(1 + a * a * 3));
  EXPECT_NEAR(at("smith-ggx", {a}, mirror), g1 * g1, 1e-15);
  // V-cavity at H = N: min(1, 2 cos_o / v.h) = min(1, 2).
  EXPECT_DOUBLE_EQ(at("v-cavity", {}, mirror), 1.0);
  // Grazing: V and L at 80 degrees on either side, H = N, v.h = cos 80.
  const Geometry grazing = from_vectors(direction(1.396, 0), direction(1.396, kPi));
  EXPECT_DOUBLE_EQ(at("v-cavity", {}, grazing), 1.0);
  // V = N, L at 80 degrees: v.h = cos 40, cos_h = cos 40.
  const Geometry tilted = from_vectors({0, 0, 1}, direction(1.396, 0));
  const double vc = std::min(1.0, 2 * std::cos(0.698) * std::cos(1.396) / std::cos(0.698));
  EXPECT_NEAR(at("v-cavity", {}, tilted), vc, 1e-12);
  // Retro-reflection: V = L, the back vector is N.
  const Geometry retro = from_vectors(direction(0.7, 1.0), direction(0.7, 1.0));
  EXPECT_NEAR(at("retro-blinn", {0.7, 30}, retro), 0.7, 1e-14);
  EXPECT_NEAR(at("retro-beckmann", {0.8, 0.3}, retro), 0.8 / (4 * kPi * 0.09), 1e-13);
  // retro-schlick at V = L: K'.R = cos th_v, R being V's mirror image.
  EXPECT_NEAR(at("retro-schlick", {0.2}, retro), 0.2 + 0.8 * std::pow(1 - std::cos(0.7), 5), 1e-14);
}

TEST(ModelComponentValues, WalterApproximatesSmithBeckmann) {
  for (double alpha : {0.05, 0.2, 0.5, 1.0})
    for (double theta = 0.05; theta < 1.52; theta += 0.01) {
      const Geometry g = from_vectors({0, 0, 1}, direction(theta, 0.4));
      // G1(V = N) = 1, so the factors are G1(L).
      const double exact = at("smith-beckmann", {alpha}, g), approx = at("walter", {alpha}, g);
      EXPECT_NEAR(approx, exact, 0.0035 * exact + 1e-4) << "alpha " << alpha << " theta " << theta;
    }
}

TEST(ModelComponentValues, BeckmannLobesIntegrateToAQuarterOfKs) {
  // ALTA's beckmann is the Beckmann distribution D / 4: the integral of
  // 4 f cos th_h over the half vectors is ks. With V = N, L = 2 (V.h) h - V
  // has half vector h (up to th_h = 45 degrees; alpha = 0.2 has no mass
  // beyond).
  for (const std::string name : {"beckmann", "retro-beckmann"}) {
    const double ks = 0.7, alpha = 0.2;
    double sum = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double th = (i + 0.5) * (kPi / 4) / n;
      const std::array<double, 3> h = direction(th, 0.3);
      std::array<double, 3> l = {2 * h[2] * h[0], 2 * h[2] * h[1], 2 * h[2] * h[2] - 1};
      std::array<double, 3> v = {0, 0, 1};
      // The retro lobe's back vector is the bisector of V and L's mirror
      // image: mirror L for it.
      if (name == "retro-beckmann") l = {-l[0], -l[1], l[2]};
      const double f = at(name, {ks, alpha}, from_vectors(v, l));
      sum += 4 * f * std::cos(th) * 2 * kPi * std::sin(th) * (kPi / 4) / n;
    }
    EXPECT_NEAR(sum, ks, 1e-6) << name;
  }
}

// The ABC model as written in shared/data/README.md, from the angles, with
// Fresnel from Snell's law: independent of the component's code.
double abc_reference(const Geometry& g, double kd, double A, double B, double C, double ior) {
  const double ci = g.L[2], co = g.V[2];
  const double h[3] = {g.L[0] + g.V[0], g.L[1] + g.V[1], g.L[2] + g.V[2]};
  const double hn = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  const double ch = h[2] / hn;
  const double ih = (g.L[0] * h[0] + g.L[1] * h[1] + g.L[2] * h[2]) / hn;
  const double oh = (g.V[0] * h[0] + g.V[1] * h[1] + g.V[2] * h[2]) / hn;
  const double st = std::sqrt(1 - ih * ih) / ior, ct = std::sqrt(1 - st * st);
  const double rs = std::pow((ih - ior * ct) / (ih + ior * ct), 2);
  const double rp = std::pow((ior * ih - ct) / (ior * ih + ct), 2);
  const double F = 0.5 * (rs + rp);
  const double D = A / std::pow(1 + B * (1 - ch), C);
  const double G = std::min({1.0, 2 * ch * ci / ih, 2 * ch * co / oh});
  return kd / kPi + F * D * G / (kPi * ci * co);
}

TEST(ModelComponentValues, AbcMatchesThePublishedFormula) {
  // Löw et al. 2012's fit of MERL alum-bronze (reference-fits/abc_low2012_merl_fits.csv).
  const double kd[3] = {0.024514, 0.022346, 0.016220};
  const double A[3] = {51.714554, 37.932693, 27.373095};
  const double B = 10482.133789, C = 0.816737, ior = 2.236525;
  Model m = Model::parse("lambert + abc", 3);
  m.parameter("kd").values.assign(kd, kd + 3);
  m.parameter("A").values.assign(A, A + 3);
  m.parameter("B").values = {B};
  m.parameter("C").values = {C};
  m.parameter("ior").values = {ior};
  m.relayout();
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    const Geometry g = random_geometry(rng);
    double out[3];
    m.evaluate(g, out);
    for (int c = 0; c < 3; ++c) {
      const double ref = abc_reference(g, kd[c], A[c], B, C, ior);
      EXPECT_NEAR(out[c], ref, 1e-12 * ref) << "channel " << c;
    }
  }
}

// SGD as dj_brdf evaluates it, from the angles (Bagher et al. 2012).
double sgd_reference(const Geometry& g, const double* q) {
  const double rhoS = q[0], alpha = q[1], p = q[2], kap = q[3], f0 = q[4], f1 = q[5], lambda = q[6],
               c = q[7], k = q[8], theta0 = q[9];
  const double th_i = std::acos(g.L[2]), th_o = std::acos(g.V[2]);
  const double h[3] = {g.L[0] + g.V[0], g.L[1] + g.V[1], g.L[2] + g.V[2]};
  const double hn = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  const double th_h = std::acos(h[2] / hn);
  const double cd = (g.L[0] * h[0] + g.L[1] * h[1] + g.L[2] * h[2]) / hn;
  const double F = f0 - cd * f1 + std::pow(1 - cd, 5.0) * (1 - f0);
  const double c2 = std::cos(th_h) * std::cos(th_h);
  const double ax = alpha + (1 - c2) / c2 / alpha;
  const double D = kap * std::exp(-ax) / kPi / (std::pow(ax, p) * c2 * c2);
  auto g1 = [&](double th) {
    const double t = std::max(0.0, th - theta0);
    return std::min(1.0, std::max(0.0, 1 + lambda * (1 - std::exp(c * std::pow(t, k)))));
  };
  return rhoS * F * D * g1(th_i) * g1(th_o) / (std::cos(th_i) * std::cos(th_o)) / kPi;
}

TEST(ModelComponentValues, SgdMatchesDjBrdf) {
  // Bagher et al. 2012's fits of MERL alum-bronze, red channel, and of
  // gray-plastic, green channel (reference-fits/sgd_bagher2012_merl_fits.csv).
  const double fits[2][10] = {{0.0364976, 0.014832, 0.459076, 46.3841, 6.05524, 5.05524, 2.60672,
                               1.12717e-07, 47.783, 0.205635},
                              {0.517207, 0.00848095, 0.556548, 68.3098, 0.0438899, 0.0221893,
                               1.76597, 5.31845e-08, 63.2018, 0.283768}};
  std::mt19937_64 rng(9);
  for (const auto& q : fits) {
    const std::vector<double> x(q, q + 10);
    for (int trial = 0; trial < 2000; ++trial) {
      const Geometry g = random_geometry(rng);
      const double ref = sgd_reference(g, q);
      EXPECT_NEAR(at("sgd", x, g), ref, 1e-10 * std::abs(ref) + 1e-300);
    }
  }
}

TEST(ModelComponentValues, DisneyDiffuseRetroReflection) {
  // Base colour only (specular 0, rough 1): at retro-reflection v.h = 1,
  // Fd90 = 2.5, Fd = (1 + 1.5 FL)(1 + 1.5 FV); the specular lobe has F = FH = 0.
  const double b = 0.5, th = 1.2;
  const Geometry g = from_vectors(direction(th, 0), direction(th, 0));
  const double fl = std::pow(1 - std::cos(th), 5);
  const double fd = (1 + 1.5 * fl) * (1 + 1.5 * fl);
  EXPECT_NEAR(at("disney", {b, 0, 0, 0, 1, 0, 0, 0, 1}, g), std::pow(b, 2.2) / kPi * fd, 1e-14);
  // Metallic removes the diffuse part and tints the specular: F0 = baseColor^2.2.
  const Geometry n = from_vectors({0, 0, 1}, {0, 0, 1});
  EXPECT_NEAR(at("disney", {b, 1, 0, 0.5, 0.5, 0, 0, 0, 1}, n),
              std::pow(b, 2.2) / (4 * kPi * std::pow(0.5, 4)), 1e-12);
}

// ALTA's hand-written Jacobians (nonlinear_function_beckmann, _ward) are
// wrong; the Jets here agree with finite differences where they do not.
TEST(ModelComponentValues, AltaJacobiansDisagreeWithFiniteDifferences) {
  const Geometry g = from_vectors(direction(0.9, 0.3), direction(0.2, 0.8));
  auto fd = [&](const std::string& name, std::vector<double> x, std::size_t k) {
    const double h = 1e-6 * x[k];
    std::vector<double> xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    return (at(name, xp, g) - at(name, xm, g)) / (xp[k] - xm[k]);
  };
  {
    const double ks = 0.6, a = 0.3, c = g.cos_h, c2 = c * c;
    const double expo = std::exp((c2 - 1) / (a * a * c2));
    const double alta = -ks * (expo / 4) * ((2 * a * c) / (kPi * a * a * a * a * c2)) *
                        (1 + (c2 - 1) * c / (a * a * c2 * c));
    const double truth = fd("beckmann", {ks, a}, 1);
    EXPECT_GT(std::abs(alta - truth), 0.1 * std::abs(truth));
    EXPECT_NEAR(jet_value(component("beckmann"), {ks, a}, g).v[1], truth, 1e-6 * std::abs(truth));
  }
  {
    const double ks = 0.6, ax = 0.3, ay = 0.2;
    const double hx = g.H[0] / ax, hy = g.H[1] / ay;
    const double gauss = std::exp(-(hx * hx + hy * hy) / (g.H[2] * g.H[2]));
    const double fact = 1 / (4 * kPi * ax * ay * std::sqrt(g.cos_i * g.cos_o));
    const double alta = ks * fact * (1 / ax) * (((2 * g.H[0] * hx) / g.H[2]) * gauss - 1);
    const double truth = fd("ward", {ks, ax, ay}, 1);
    EXPECT_GT(std::abs(alta - truth), 0.1 * std::abs(truth));
    EXPECT_NEAR(jet_value(component("ward"), {ks, ax, ay}, g).v[1], truth, 1e-6 * std::abs(truth));
  }
}

// The published fits in ../shared/data/reference-fits (beside the
// checkout; the test skips without them): every row lies inside the
// parameters' bounds and evaluates, with its derivatives, to finite values.
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::vector<std::map<std::string, std::string>> rows;
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    return cells;
  };
  if (!std::getline(in, line)) return rows;
  header = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(ModelComponentPublished, AbcAndSgdFitsAreInBoundsAndFinite) {
  const std::string dir = std::string(ALTA_TEST_DATA) + "/../../../shared/data/reference-fits/";
  const auto abc = read_csv(dir + "abc_low2012_merl_fits.csv");
  const auto sgd = read_csv(dir + "sgd_bagher2012_merl_fits.csv");
  if (abc.empty() || sgd.empty()) GTEST_SKIP() << "no " << dir;
  const char* channel[3] = {"_r", "_g", "_b"};
  std::vector<std::pair<std::string, std::vector<double>>> cases;
  for (const auto& row : abc)
    for (const char* ch : channel)
      cases.push_back({"abc",
                       {std::stod(row.at(std::string("A") + ch)), std::stod(row.at("B")),
                        std::stod(row.at("C")), std::stod(row.at("ior"))}});
  for (const auto& row : sgd)
    for (const char* ch : channel) {
      std::vector<double> x;
      for (const auto& p : component("sgd").info().parameters)
        x.push_back(std::stod(row.at(p.name + ch)));
      cases.push_back({"sgd", x});
    }
  EXPECT_EQ(cases.size(), 3u * (abc.size() + sgd.size()));
  std::mt19937_64 rng(23);
  for (const auto& [name, x] : cases) {
    const Component& c = component(name);
    for (std::size_t k = 0; k < x.size(); ++k) {
      EXPECT_GE(x[k], c.info().parameters[k].lower) << name << "." << c.info().parameters[k].name;
      EXPECT_LE(x[k], c.info().parameters[k].upper) << name << "." << c.info().parameters[k].name;
    }
    for (int trial = 0; trial < 200; ++trial) {
      const Geometry g = random_geometry(rng);
      const Jet j = jet_value(c, x, g);
      ASSERT_TRUE(std::isfinite(j.a)) << name;
      ASSERT_EQ(j.a, value(c, x, g)) << name;
      for (std::size_t k = 0; k < x.size(); ++k)
        ASSERT_TRUE(std::isfinite(j.v[static_cast<int>(k)]))
            << name << " d/d" << c.info().parameters[k].name;
    }
  }
}

// man/alta-models.7 stays true to the registry: a section per component,
// with each parameter and whether it is per channel or shared.
TEST(ModelComponentDocs, ManPageDescribesEveryComponent) {
  std::ifstream in(std::string(ALTA_TEST_DATA) + "/../../man/alta-models.7");
  ASSERT_TRUE(in) << "no man/alta-models.7";
  std::stringstream ss;
  ss << in.rdbuf();
  std::string page = ss.str();
  auto unescape = [](std::string s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '-') {
        out += '-';
        ++i;
      } else {
        out += s[i];
      }
    }
    return out;
  };
  page = unescape(page);
  for (const Component* c : all_components()) {
    const auto& info = c->info();
    const std::string heading = "\n.SS " + info.name + "\n";
    const std::size_t at = page.find(heading);
    ASSERT_NE(at, std::string::npos) << "no section for " << info.name;
    const std::size_t end = std::min(page.find("\n.SS ", at + 1), page.find("\n.SH ", at + 1));
    const std::string section = page.substr(at, end - at);
    for (const auto& p : info.parameters) {
      const std::string entry =
          "\n.B " + p.name + "\n" + (p.per_channel ? "per channel" : "shared");
      EXPECT_NE(section.find(entry), std::string::npos) << info.name << "." << p.name;
    }
    if (info.parameters.empty()) {
      EXPECT_NE(section.find("No parameters."), std::string::npos);
    }
  }
}

// --- models ------------------------------------------------------------------

TEST(ModelComponentModels, CompoundModelEvaluatesItsTerms) {
  Model m = Model::parse("lambert + ggx*schlick*smith-ggx", 3);
  m.parameter("kd").values = {0.1, 0.2, 0.3};
  m.parameter("ks").values = {0.5, 0.6, 0.7};
  m.parameter("ggx.alpha").values = {0.25};
  m.parameter("f0").values = {0.04, 0.05, 0.06};
  m.parameter("smith-ggx.alpha").values = {0.35};
  m.relayout();
  EXPECT_EQ(m.free_count(), 11);
  EXPECT_THROW(m.parameter("alpha"), UsageError);  // ggx.alpha or smith-ggx.alpha
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Geometry g = random_geometry(rng);
    double out[3];
    m.evaluate(g, out);
    const double kd[3] = {0.1, 0.2, 0.3}, ks[3] = {0.5, 0.6, 0.7}, f0[3] = {0.04, 0.05, 0.06};
    for (int c = 0; c < 3; ++c) {
      const double expected = at("lambert", {kd[c]}, g) + at("ggx", {ks[c], 0.25}, g) *
                                                              at("schlick", {f0[c]}, g) *
                                                              at("smith-ggx", {0.35}, g);
      EXPECT_DOUBLE_EQ(out[c], expected);
    }
  }
}

TEST(ModelComponentModels, ModelJacobianAgreesWithFiniteDifferences) {
  for (const std::string expression :
       {"lambert + ggx*schlick*smith-ggx", "lambert + beckmann", "lambert + abc",
        "cook-torrance + lafortune + lafortune", "disney*fresnel", "retro-blinn*retro-schlick"}) {
    Model m = Model::parse(expression, 3);
    const int n = m.free_count();
    ASSERT_LE(n, 32) << expression;
    std::vector<double> x(static_cast<std::size_t>(n));
    m.get_free(x.data());
    std::mt19937_64 rng(17);
    for (int trial = 0; trial < 50; ++trial) {
      const Geometry g = random_geometry(rng);
      std::vector<Jet32> xj(x.size());
      for (int k = 0; k < n; ++k)
        xj[static_cast<std::size_t>(k)] = Jet32(x[static_cast<std::size_t>(k)], k);
      Jet32 out[3];
      m.evaluate(xj.data(), g, out);
      double vals[3];
      m.evaluate(x.data(), g, vals);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(out[c].a, vals[c]) << expression;
      for (int k = 0; k < n; ++k) {
        const double h = 1e-6 * std::max(std::abs(x[static_cast<std::size_t>(k)]), 1e-3);
        std::vector<double> xp = x, xm = x;
        xp[static_cast<std::size_t>(k)] += h;
        xm[static_cast<std::size_t>(k)] -= h;
        double fp[3], fm[3];
        m.evaluate(xp.data(), g, fp);
        m.evaluate(xm.data(), g, fm);
        for (int c = 0; c < 3; ++c) {
          const double fd =
              (fp[c] - fm[c]) / (xp[static_cast<std::size_t>(k)] - xm[static_cast<std::size_t>(k)]);
          const double jd = out[c].v[k];
          EXPECT_NEAR(jd, fd,
                      1e-5 * std::max(std::abs(jd), std::abs(fd)) +
                          1e-10 * std::max(std::abs(fp[c]), std::abs(fm[c])) / h)
              << expression << " d/d" << m.free_names()[static_cast<std::size_t>(k)];
        }
      }
    }
  }
}

TEST(ModelComponentModels, ParseRejectsWhatIsNotAModel) {
  EXPECT_THROW(Model::parse("schlick*smith-ggx", 3), UsageError);  // no lobe
  EXPECT_THROW(Model::parse("ggx*beckmann", 3), UsageError);       // two lobes
  EXPECT_THROW(Model::parse("ggx*phong", 3), UsageError);          // unknown
  EXPECT_NO_THROW(Model::parse("lambert + ggx*fresnel*walter + ward-duer*v-cavity", 1));
  EXPECT_NO_THROW(Model::parse("schlick*ggx", 3));  // factors may come first
}

// Sharp lobes next to the normal (th_h from 1e-7 to 0.02, alpha = 1e-3,
// where tan^2 th_h / alpha^2 reaches 400) against their formulas in long
// double from the same directions. With tan^2 th_h taken as (1 - cos^2) /
// cos^2 (and ggx's cos^2 (alpha^2 - 1) + 1) they were off by up to 4e-10
// (ggx 8e-10) there; from the half vector's components, within 1e-13.
TEST(ModelComponentModels, SharpLobesKeepTheirPrecisionNextToTheNormal) {
  using ld = long double;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  const double alpha = 1e-3;
  for (const char* name : {"beckmann", "ward-iso", "ward-duer-iso", "ggx", "retro-beckmann"}) {
    const bool retro = name == std::string("retro-beckmann");
    auto m = Model::parse(name, 1);
    m.parameter("ks").values = {1.0};
    m.parameter("alpha").values = {alpha};
    m.relayout();
    double worst = 0;
    for (int i = 0; i < 300; ++i) {
      // L, and V its mirror image about h (for retro-beckmann, about the
      // back vector: V's x and y negated).
      const double th = std::pow(10.0, -7 + 5.3 * u(rng)), ph = 2 * M_PI * u(rng);
      const double tl = 0.1 + 0.9 * u(rng), pl = 2 * M_PI * u(rng);
      const double h[3] = {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
      double d[6] = {0,           0, 0, std::sin(tl) * std::cos(pl), std::sin(tl) * std::sin(pl),
                     std::cos(tl)};
      const double lh = d[3] * h[0] + d[4] * h[1] + d[5] * h[2];
      for (int k = 0; k < 3; ++k) d[k] = 2 * lh * h[k] - d[3 + k];
      if (retro) d[0] = -d[0], d[1] = -d[1];
      if (!(d[2] > 0.05)) continue;
      double got = 0;
      m.evaluate(Geometry::from_cartesian(d), &got);
      // The reference, from the same (double) directions.
      const ld hx = ld(d[0]) + (retro ? -ld(d[3]) : ld(d[3]));
      const ld hy = ld(d[1]) + (retro ? -ld(d[4]) : ld(d[4]));
      const ld hz = ld(d[2]) + ld(d[5]);
      const ld n2 = hx * hx + hy * hy + hz * hz;
      const ld c2 = hz * hz / n2, s2 = (hx * hx + hy * hy) / n2, a2 = ld(alpha) * alpha;
      const ld ci = d[5], co = d[2], pi = std::numbers::pi_v<ld>;
      ld want = 0;
      if (name == std::string("ggx")) {
        const ld t = c2 * a2 + s2;
        want = a2 / (4 * pi * ci * co * t * t);
      } else if (name == std::string("ward-iso")) {
        want = std::exp(-s2 / c2 / a2) / (4 * pi * a2 * std::sqrt(ci * co));
      } else if (name == std::string("ward-duer-iso")) {
        want = std::exp(-s2 / c2 / a2) / (4 * pi * a2 * ci * co);
      } else {
        want = std::exp(-s2 / c2 / a2) / (4 * pi * a2 * c2 * c2);
      }
      worst = std::max(worst, static_cast<double>(std::abs((got - want) / want)));
    }
    EXPECT_LT(worst, 1e-12) << name;
  }
}

}  // namespace
}  // namespace alta::model
