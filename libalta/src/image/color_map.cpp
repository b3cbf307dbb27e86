#include "alta/image/color_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "alta/image/tone_map.h"
#include "image/color_map_tables.h"

namespace alta::image {
namespace {

using Vec3 = std::array<double, 3>;

Rgba8 from_table(const tables::Table& table, double t) {
  // matplotlib's ListedColormap: N equal bins over [0, 1], t = 1 in the last.
  const int i = std::clamp(static_cast<int>(std::floor(t * 256)), 0, 255);
  const auto& c = table[static_cast<std::size_t>(i)];
  return {to_8bit(c[0]), to_8bit(c[1]), to_8bit(c[2]), 255};
}

// Moreland's cool-to-warm map, through linear sRGB, CIE XYZ (D65) and
// CIELAB to his Msh coordinates (M the distance from Lab's origin, s the
// angle from the L axis, h the hue angle) and back. The white of XYZ is the
// matrix's image of linear (1, 1, 1), so that a grey of Msh (s = 0) comes
// back as a grey: equal R, G and B.
constexpr std::array<Vec3, 3> kRgbToXyz = {
    {{0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}}};

Vec3 times(const std::array<Vec3, 3>& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
          m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

std::array<Vec3, 3> inverse(const std::array<Vec3, 3>& m) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  std::array<Vec3, 3> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      // The cofactor of m[j][i], by cyclic indices.
      const int a = (j + 1) % 3, b = (j + 2) % 3, c = (i + 1) % 3, d = (i + 2) % 3;
      r[i][j] = (m[a][c] * m[b][d] - m[a][d] * m[b][c]) / det;
    }
  return r;
}

const Vec3 kWhite = times(kRgbToXyz, {1, 1, 1});

double lab_f(double t) {
  constexpr double d = 6.0 / 29;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29;
}
double lab_f_inverse(double t) {
  constexpr double d = 6.0 / 29;
  return t > d ? t * t * t : 3 * d * d * (t - 4.0 / 29);
}

Vec3 msh_of(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const Vec3 lin = {srgb_decode(r / 255.0), srgb_decode(g / 255.0), srgb_decode(b / 255.0)};
  const Vec3 xyz = times(kRgbToXyz, lin);
  const double fx = lab_f(xyz[0] / kWhite[0]), fy = lab_f(xyz[1] / kWhite[1]),
               fz = lab_f(xyz[2] / kWhite[2]);
  const double L = 116 * fy - 16, A = 500 * (fx - fy), B = 200 * (fy - fz);
  const double M = std::sqrt(L * L + A * A + B * B);
  return {M, std::acos(L / M), std::atan2(B, A)};
}

Rgba8 color_of_msh(const Vec3& msh) {
  const double L = msh[0] * std::cos(msh[1]);
  const double A = msh[0] * std::sin(msh[1]) * std::cos(msh[2]);
  const double B = msh[0] * std::sin(msh[1]) * std::sin(msh[2]);
  const double fy = (L + 16) / 116, fx = fy + A / 500, fz = fy - B / 200;
  const Vec3 xyz = {kWhite[0] * lab_f_inverse(fx), kWhite[1] * lab_f_inverse(fy),
                    kWhite[2] * lab_f_inverse(fz)};
  static const std::array<Vec3, 3> kXyzToRgb = inverse(kRgbToXyz);
  const Vec3 lin = times(kXyzToRgb, xyz);
  return {to_8bit(srgb_encode(lin[0])), to_8bit(srgb_encode(lin[1])), to_8bit(srgb_encode(lin[2])),
          255};
}

// Moreland's AdjustHue: the hue of an unsaturated end, turned so that the
// map moves away from the saturated end's hue at a constant rate.
double adjust_hue(const Vec3& saturated, double m_unsaturated) {
  if (saturated[0] >= m_unsaturated) return saturated[2];
  const double spin = saturated[1] *
                      std::sqrt(m_unsaturated * m_unsaturated - saturated[0] * saturated[0]) /
                      (saturated[0] * std::sin(saturated[1]));
  return saturated[2] > -std::numbers::pi / 3 ? saturated[2] + spin : saturated[2] - spin;
}

Rgba8 cool_to_warm(double t) {
  static const Vec3 kCool = msh_of(59, 76, 192), kWarm = msh_of(180, 4, 38);
  Vec3 a = kCool, b = kWarm;
  double hue_gap = std::abs(a[2] - b[2]);
  if (hue_gap > std::numbers::pi) hue_gap = 2 * std::numbers::pi - hue_gap;
  if (a[1] > 0.05 && b[1] > 0.05 && hue_gap > std::numbers::pi / 3) {
    // Ends of distant hues meet at an unsaturated middle, white at M.
    const double mid = std::max({a[0], b[0], 88.0});
    if (t < 0.5) {
      b = {mid, 0, 0};
      t = 2 * t;
    } else {
      a = {mid, 0, 0};
      t = 2 * t - 1;
    }
  }
  if (a[1] < 0.05 && b[1] > 0.05)
    a[2] = adjust_hue(b, a[0]);
  else if (b[1] < 0.05 && a[1] > 0.05)
    b[2] = adjust_hue(a, b[0]);
  return color_of_msh(
      {(1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1], (1 - t) * a[2] + t * b[2]});
}

}  // namespace

std::string_view name(ColorMap map) {
  switch (map) {
    case ColorMap::kViridis:
      return "viridis";
    case ColorMap::kMagma:
      return "magma";
    case ColorMap::kDiverging:
      return "diverging";
  }
  return "";
}

std::vector<std::string_view> color_map_names() { return {"viridis", "magma", "diverging"}; }

std::optional<ColorMap> parse_color_map(std::string_view s) {
  for (ColorMap m : {ColorMap::kViridis, ColorMap::kMagma, ColorMap::kDiverging})
    if (s == name(m)) return m;
  return std::nullopt;
}

Rgba8 map_color(ColorMap map, double t) {
  t = std::isnan(t) ? 0 : std::clamp(t, 0.0, 1.0);
  switch (map) {
    case ColorMap::kViridis:
      return from_table(tables::kViridis, t);
    case ColorMap::kMagma:
      return from_table(tables::kMagma, t);
    case ColorMap::kDiverging:
      return cool_to_warm(t);
  }
  return {};
}

}  // namespace alta::image
