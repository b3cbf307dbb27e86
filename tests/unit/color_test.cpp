// Colour from spectra (color/cie.h, color/srgb.h). The references are
// worked out apart from the code under test: published figures of the
// CIE's tables, the definition of the colour integrated by a plain
// midpoint rule on a fine grid, the standard's own inverse matrix.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "alta/color/cie.h"
#include "alta/color/srgb.h"
#include "alta/error.h"

namespace alta::color {
namespace {

// The definition, X = integral f S x-bar / integral S y-bar, with f the
// data's values joined by straight lines and zero outside their range,
// integrated by the midpoint rule at 0.001 nm: a quadrature of its own,
// nothing shared with spectral_weights but observer() and
// illuminant_power().
std::array<double, 3> by_definition(const std::vector<double>& w, const std::vector<double>& f,
                                    Illuminant s) {
  constexpr double h = 0.001;
  std::array<double, 3> num{};
  double den = 0;
  for (double l = kObserverFirst + h / 2; l < kObserverLast; l += h) {
    const auto c = observer(l);
    const double p = illuminant_power(s, l);
    den += p * c[1] * h;
    if (l < w.front() || l > w.back()) continue;
    std::size_t j = 0;
    while (j + 2 < w.size() && l > w[j + 1]) ++j;
    const double t = (l - w[j]) / (w[j + 1] - w[j]);
    const double v = f[j] + (f[j + 1] - f[j]) * t;
    for (int k = 0; k < 3; ++k) num[k] += v * p * c[k] * h;
  }
  return {num[0] / den, num[1] / den, num[2] / den};
}

std::array<double, 3> colour_of(const SpectralWeights& sw, const std::vector<double>& f) {
  const std::size_t n = f.size();
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k)
    for (std::size_t j = 0; j < n; ++j) out[k] += sw.weights[k * n + j] * f[j];
  return out;
}

std::array<double, 3> times(const Matrix3& m, const std::array<double, 3>& v) {
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i] += m[i][j] * v[j];
  return out;
}

std::vector<double> steps(double first, double last, double step) {
  std::vector<double> w;
  for (double l = first; l <= last + 1e-9; l += step) w.push_back(l);
  return w;
}

TEST(ColorTables, TheObserverHasItsPublishedFigures) {
  // Rows of the CIE's 1 nm table (as in pbrt-v3's CIE_X, CIE_Y, CIE_Z) at
  // 5 nm rows, and the peak of y-bar, 1 at 555 nm.
  EXPECT_DOUBLE_EQ(observer(400)[0], 0.01431);
  EXPECT_DOUBLE_EQ(observer(555)[0], 0.5120501);
  EXPECT_DOUBLE_EQ(observer(700)[0], 0.01135916);
  EXPECT_DOUBLE_EQ(observer(555)[1], 1.0);
  EXPECT_DOUBLE_EQ(observer(450)[2], 1.77211);
  double y_peak = 0, at = 0;
  for (double l = 360; l <= 830; l += 5)
    if (observer(l)[1] > y_peak) y_peak = observer(l)[1], at = l;
  EXPECT_EQ(at, 555);
  // Between rows the observer is linear; outside 360..830 it is zero.
  EXPECT_DOUBLE_EQ(observer(557.5)[1], (1.0 + 0.995) / 2);
  EXPECT_EQ(observer(359.9)[1], 0);
  EXPECT_EQ(observer(830.1)[0], 0);
  // Sums at 5 nm times 5: the integral of y-bar is pbrt-v3's
  // CIE_Y_integral (106.856895, the 1 nm table's sum) to the rounding of
  // the coarser grid, and the three integrals are equal (the observer's
  // white of equal energy is x = y = 1/3), which a mistyped row breaks.
  std::array<double, 3> sum{};
  for (double l = 360; l <= 830; l += 5)
    for (int k = 0; k < 3; ++k) sum[k] += 5 * observer(l)[k];
  EXPECT_NEAR(sum[1], 106.856895, 1e-3);
  EXPECT_NEAR(sum[0] / (sum[0] + sum[1] + sum[2]), 1.0 / 3, 1e-4);
  EXPECT_NEAR(sum[1] / (sum[0] + sum[1] + sum[2]), 1.0 / 3, 1e-4);
}

TEST(ColorTables, D65HasItsPublishedWhite) {
  EXPECT_EQ(illuminant_power(Illuminant::kD65, 560), 100);
  EXPECT_EQ(illuminant_power(Illuminant::kD65, 300), 0);
  EXPECT_EQ(illuminant_power(Illuminant::kE, 300), 1);
  // CIE 15:2004 Table T.3: D65's white for the 2-degree observer is
  // x = 0.31272, y = 0.32903 (computed there at 1 nm; here at 5 nm).
  const auto w = white(Illuminant::kD65);
  const double s = w[0] + w[1] + w[2];
  EXPECT_NEAR(w[0] / s, 0.31272, 5e-5);
  EXPECT_NEAR(w[1] / s, 0.32903, 5e-5);
  EXPECT_EQ(w[1], 1);
  const auto e = white(Illuminant::kE);
  EXPECT_NEAR(e[0], 1, 2e-4);
  EXPECT_NEAR(e[2], 1, 5e-4);
}

TEST(ColorSpectra, AConstantSpectrumIsTheWhiteScaled) {
  const double c = 0.37;
  const auto w = steps(360, 830, 10);
  const std::vector<double> f(w.size(), c);
  for (auto s : {Illuminant::kD65, Illuminant::kE}) {
    const auto sw = spectral_weights(w, s);
    const auto xyz = colour_of(sw, f);
    EXPECT_NEAR(xyz[1], c, 1e-12);
    const auto wh = white(s);
    EXPECT_NEAR(xyz[0], c * wh[0], 1e-12);
    EXPECT_NEAR(xyz[2], c * wh[2], 1e-12);
    EXPECT_EQ(sw.missing, (std::array<double, 3>{0, 0, 0}));
    EXPECT_EQ(sw.widest_step, 10);
  }
  // Under D65, sRGB's white: grey (c, c, c), to the precision of the
  // standard's four-decimal matrix and of its white (x, y = 0.3127,
  // 0.3290, which D65's table gives as 0.31274, 0.32904): 3.4e-4 in R.
  const auto rgb = times(xyz_to_srgb(), colour_of(spectral_weights(w, Illuminant::kD65), f));
  for (double v : rgb) EXPECT_NEAR(v, c, 5e-4 * c);
}

TEST(ColorSpectra, WeightsIntegrateTheDataByTheDefinition) {
  // Irregular wavelengths, some outside the observer's range, values of
  // both signs: the weights give what the definition does.
  const std::vector<double> w = {300, 372.5, 400, 412.5, 450, 505, 633, 700, 812, 900};
  const std::vector<double> f = {0.3, 0.1, 0.9, -0.2, 0.5, 1.5, 0.05, 0.7, 0.2, 0.4};
  for (auto s : {Illuminant::kD65, Illuminant::kE}) {
    const auto got = colour_of(spectral_weights(w, s), f);
    const auto want = by_definition(w, f, s);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-7) << k;
  }
}

TEST(ColorSpectra, ANarrowLineHasTheSpectralLocusColour) {
  // A line 1 nm wide at 555 nm: its chromaticity is the spectral locus
  // there, x-bar, y-bar, z-bar over their sum (CIE 15: 0.3373, 0.6589).
  const std::vector<double> w = {554, 555, 556}, f = {0, 1, 0};
  const auto xyz = colour_of(spectral_weights(w, Illuminant::kD65), f);
  const double s = xyz[0] + xyz[1] + xyz[2];
  EXPECT_NEAR(xyz[0] / s, 0.3373, 2e-4);
  EXPECT_NEAR(xyz[1] / s, 0.6589, 2e-4);
  // And its Y: 1 nm of D65 at 555 nm seen with y-bar = 1, over the white.
  const auto want = by_definition(w, f, Illuminant::kD65);
  EXPECT_NEAR(xyz[1], want[1], 1e-9);
}

TEST(ColorSpectra, TheRangeOfCornellsFilesMissesLittle) {
  // 400..700 nm at 10 nm, Cornell's ASTM files: what a white of 1 there
  // misses, by the definition.
  const auto w = steps(400, 700, 10);
  const std::vector<double> one(w.size(), 1.0);
  const auto sw = spectral_weights(w, Illuminant::kD65);
  const auto full = white(Illuminant::kD65);
  const auto part = by_definition(w, one, Illuminant::kD65);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sw.missing[k], 1 - part[k] / full[k], 1e-7) << k;
  EXPECT_GT(sw.missing[2], sw.missing[1]);
  EXPECT_LT(std::max({sw.missing[0], sw.missing[1], sw.missing[2]}), 0.01);
}

TEST(ColorSpectra, SpectraWithoutAColourAreRefused) {
  const auto refused = [](std::vector<double> w, const char* what) {
    try {
      spectral_weights(w, Illuminant::kD65);
      ADD_FAILURE() << "accepted; expected: " << what;
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused({}, "0 wavelengths has no colour");
  refused({550}, "1 wavelength (550 nm) has no colour");
  refused({400, 500, 450}, "450 nm follows 500 nm");
  refused({400, 400}, "400 nm follows 400 nm");
  refused({900, 1000}, "900..1000 nm lie outside the CIE observer's 360..830 nm");
  refused({200, 360}, "lie outside");
}

TEST(ColorSrgb, TheMatricesInvertEachOther) {
  const Matrix3 &a = xyz_to_srgb(), &b = srgb_to_xyz();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double ab = 0, ba = 0;
      for (int k = 0; k < 3; ++k) ab += a[i][k] * b[k][j], ba += b[i][k] * a[k][j];
      EXPECT_NEAR(ab, i == j, 1e-13);
      EXPECT_NEAR(ba, i == j, 1e-13);
    }
  // The inverse, rounded to four decimals, is the standard's own matrix
  // from RGB to XYZ (IEC 61966-2-1:1999, clause 5.2).
  const Matrix3 published{
      {{0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(b[i][j], published[i][j], 5e-5) << i << j;
  // sRGB's white, D65 at x = 0.3127, y = 0.3290, is (1, 1, 1).
  const auto rgb = times(a, {0.3127 / 0.3290, 1, (1 - 0.3127 - 0.3290) / 0.3290});
  for (double v : rgb) EXPECT_NEAR(v, 1, 2e-4);
}

}  // namespace
}  // namespace alta::color
