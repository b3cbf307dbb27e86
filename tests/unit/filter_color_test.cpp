// Converting datasets between colour kinds (filter/color.h): headers,
// values against color/'s weights and matrices applied by hand, bounds
// against the corners of their box, and what is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "alta/color/cie.h"
#include "alta/color/srgb.h"
#include "alta/error.h"
#include "alta/filter/color.h"
#include "alta/filter/evaluate.h"
#include "alta/model/model.h"
#include "alta/stream/sink.h"

namespace alta::filter {
namespace {

using color::Illuminant;
using color::Matrix3;
using color::spectral_weights;
using color::srgb_to_xyz;
using color::xyz_to_srgb;
using param::OutputKind;

std::array<double, 3> times(const Matrix3& m, const std::array<double, 3>& v) {
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i] += m[i][j] * v[j];
  return out;
}

stream::Header header(OutputKind kind, int dim_out, bool bounds = false) {
  stream::Header h;
  h.parametrization = param::Parametrization::kRusinThTdPd;
  h.dim_in = 3;
  h.output_kind = kind;
  h.units = param::Units::kPerSteradian;
  h.dim_out = dim_out;
  if (bounds) h.confidence = stream::Confidence::kAsymmetric;
  h.history = {"alta-read-astm x.astm"};
  return h;
}

stream::SampleCollector::Dataset convert(ColorOptions o, const stream::Header& h,
                                         const stream::SampleBlock& samples) {
  stream::SampleCollector out;
  ColorConverter c(o, out);
  stream::copy_dataset(h, samples, c);
  EXPECT_EQ(out.datasets().size(), 1u);
  return out.datasets().at(0);
}

TEST(ColorFilter, SpectralValuesBecomeTheirColour) {
  auto h = header(OutputKind::kSpectral, 4);
  h.wavelengths = {400, 500, 600, 700};
  stream::SampleBlock b(3, 4, false);
  const double x[3] = {0.1, 0.2, 0.3}, v[4] = {0.5, 0.25, 0.125, 1};
  b.push_back(x, v);
  const auto sw = spectral_weights(h.wavelengths, Illuminant::kD65);
  std::array<double, 3> xyz{};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j) xyz[k] += sw.weights[k * 4 + j] * v[j];
  const auto rgb = times(xyz_to_srgb(), xyz);
  for (auto to : {OutputKind::kXyz, OutputKind::kRgb, OutputKind::kLuminance}) {
    const auto d = convert({to, Illuminant::kD65}, h, b);
    EXPECT_EQ(d.header.output_kind, to);
    EXPECT_EQ(d.header.dim_out, to == OutputKind::kLuminance ? 1 : 3);
    EXPECT_TRUE(d.header.wavelengths.empty());
    EXPECT_EQ(d.header.units, param::Units::kPerSteradian);
    ASSERT_NE(d.header.find_metadata("ILLUMINANT"), nullptr);
    EXPECT_EQ(*d.header.find_metadata("ILLUMINANT"), "D65");
    EXPECT_EQ(d.samples.inputs(), (alta::stream::SampleArray{0.1, 0.2, 0.3}));
    const auto& got = d.samples.values();
    if (to == OutputKind::kLuminance) {
      ASSERT_EQ(got.size(), 1u);
      EXPECT_NEAR(got[0], xyz[1], 1e-15);
    } else {
      ASSERT_EQ(got.size(), 3u);
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(got[k], to == OutputKind::kXyz ? xyz[k] : rgb[k], 1e-15);
    }
  }
  // Blue light is blue in sRGB; red light red.
  const auto d = convert({OutputKind::kRgb, Illuminant::kD65}, h, [&] {
    stream::SampleBlock two(3, 4, false);
    const double blue[4] = {1, 0, 0, 0}, red[4] = {0, 0, 1, 0};
    two.push_back(x, blue);
    two.push_back(x, red);
    return two;
  }());
  const auto& c = d.samples.values();
  EXPECT_GT(c[2], std::max(c[0], c[1]));
  EXPECT_GT(c[3], std::max(c[4], c[5]));
}

TEST(ColorFilter, RgbAndXyzGoBothWaysAndTheSameKindPasses) {
  const double x[3] = {0, 0, 0}, v[3] = {0.2, 0.5, 0.9};
  stream::SampleBlock b(3, 3, false);
  b.push_back(x, v);
  const auto xyz = convert({OutputKind::kXyz}, header(OutputKind::kRgb, 3), b);
  EXPECT_EQ(xyz.header.output_kind, OutputKind::kXyz);
  EXPECT_EQ(xyz.header.find_metadata("ILLUMINANT"), nullptr);
  const auto want = times(srgb_to_xyz(), {0.2, 0.5, 0.9});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(xyz.samples.values()[k], want[k], 1e-15);
  const auto back = convert({OutputKind::kRgb}, xyz.header, xyz.samples);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(back.samples.values()[k], v[k], 1e-14);
  const auto y = convert({OutputKind::kLuminance}, header(OutputKind::kRgb, 3), b);
  // sRGB's luminance: 0.2126 R + 0.7152 G + 0.0722 B, to the four decimals.
  EXPECT_NEAR(y.samples.values().at(0), 0.2126 * 0.2 + 0.7152 * 0.5 + 0.0722 * 0.9, 1e-4);
  const auto same = convert({OutputKind::kRgb}, header(OutputKind::kRgb, 3), b);
  EXPECT_EQ(same.header, header(OutputKind::kRgb, 3));
  EXPECT_EQ(same.samples.values(), (alta::stream::SampleArray{0.2, 0.5, 0.9}));
}

TEST(ColorFilter, BoundsAreTheBoxOfTheImageOfTheBox) {
  // XYZ to sRGB has negative entries: each bound is the extreme of the
  // eight corners of the input box.
  stream::SampleBlock b(3, 3, true);
  const double x[3] = {0, 0, 0}, v[3] = {0.3, 0.4, 0.5}, lo[3] = {0.25, 0.3, 0.45},
               up[3] = {0.32, 0.5, 0.6};
  b.push_back(x, v, lo, up);
  const auto d = convert({OutputKind::kRgb}, header(OutputKind::kXyz, 3, true), b);
  ASSERT_TRUE(d.samples.has_bounds());
  EXPECT_EQ(d.header.confidence, stream::Confidence::kAsymmetric);
  for (int k = 0; k < 3; ++k) {
    double mn = INFINITY, mx = -INFINITY;
    for (int corner = 0; corner < 8; ++corner) {
      std::array<double, 3> p;
      for (int j = 0; j < 3; ++j) p[j] = (corner >> j & 1) ? up[j] : lo[j];
      const double r = times(xyz_to_srgb(), p)[k];
      mn = std::min(mn, r);
      mx = std::max(mx, r);
    }
    EXPECT_NEAR(d.samples.lower()[k], mn, 1e-15) << k;
    EXPECT_NEAR(d.samples.upper()[k], mx, 1e-15) << k;
    EXPECT_LE(d.samples.lower()[k], d.samples.values()[k]);
    EXPECT_GE(d.samples.upper()[k], d.samples.values()[k]);
  }
}

TEST(ColorFilter, WhatHasNoColourIsRefused) {
  stream::SampleBlock b(3, 1, false);
  const auto refused = [&](ColorOptions o, const stream::Header& h, const char* what) {
    stream::SampleCollector out;
    try {
      ColorConverter c(o, out);
      c.begin(h);
      ADD_FAILURE() << "accepted; expected: " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused({OutputKind::kRgb}, header(OutputKind::kLuminance, 1), "luminance, one channel");
  refused({OutputKind::kXyz}, header(OutputKind::kUnspecified, 3), "no stated kind (3 channels)");
  refused({OutputKind::kSpectral}, header(OutputKind::kRgb, 3), "to is spectral");
  auto one = header(OutputKind::kSpectral, 1);
  one.wavelengths = {633};
  refused({OutputKind::kXyz}, one, "1 wavelength (633 nm) has no colour");
  // Luminance asked of luminance passes.
  const double x[3] = {0, 0, 0}, v[1] = {2};
  b.push_back(x, v);
  const auto d = convert({OutputKind::kLuminance}, header(OutputKind::kLuminance, 1), b);
  EXPECT_EQ(d.samples.values(), (alta::stream::SampleArray{2}));
}

// A model fitted per wavelength is evaluated to spectral values at its
// wavelengths, which alta-color then takes; one that does not know them
// gives values of no stated kind, which it refuses.
TEST(ColorFilter, ASpectralModelEvaluatesToItsWavelengths) {
  auto m = model::Model::parse("lambert", 2);
  m.origin().output_kind = OutputKind::kSpectral;
  auto h = header(OutputKind::kSpectral, 2);
  h.wavelengths = {450, 650};
  stream::SampleBlock b(3, 2, false);
  const double x[3] = {0.1, 0.2, 0.3}, v[2] = {1, 1};
  b.push_back(x, v);
  for (bool known : {true, false}) {
    m.origin().wavelengths = known ? std::vector<double>{500, 600} : std::vector<double>{};
    stream::SampleCollector out;
    ModelEvaluator eval(m, out);
    stream::copy_dataset(h, b, eval);
    const auto& got = out.datasets().at(0).header;
    EXPECT_EQ(got.output_kind, known ? OutputKind::kSpectral : OutputKind::kUnspecified);
    EXPECT_EQ(got.wavelengths, m.origin().wavelengths);
  }
}
}  // namespace
}  // namespace alta::filter
