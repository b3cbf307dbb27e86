#include "alta/color/cie.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "alta/error.h"
#include "color/tables.h"
#include "util/text.h"

namespace alta::color {
namespace {

using detail::kCie1931;
using detail::kCmfRows;
using detail::kD65;
using detail::kGridFirst;
using detail::kGridLast;
using detail::kGridStep;

// The table's interval holding wavelength w (the last one for w = 830),
// and w's position in it, 0..1; nothing outside the table.
struct GridPoint {
  std::size_t row;
  double t;
};
std::optional<GridPoint> locate(double w) {
  if (!(w >= kGridFirst && w <= kGridLast)) return std::nullopt;
  const double u = (w - kGridFirst) / kGridStep;
  const auto row = std::min(static_cast<std::size_t>(u), kCmfRows - 2);
  return GridPoint{row, u - static_cast<double>(row)};
}

double lerp(double a, double b, double t) { return a + (b - a) * t; }

// S(w) times x-bar, y-bar, z-bar at w.
std::array<double, 3> lit_observer(Illuminant illuminant, double w) {
  const auto c = observer(w);
  const double s = illuminant_power(illuminant, w);
  return {s * c[0], s * c[1], s * c[2]};
}

// The integral over [a, b] of S times the observer, channel by channel;
// a and b within the table. Simpson's rule per table interval: exact, as
// S and the observer are linear there and their product quadratic.
std::array<double, 3> lit_integral(Illuminant illuminant, double a, double b) {
  std::array<double, 3> sum{};
  for (double lo = a; lo < b;) {
    const double hi =
        std::min(b, kGridFirst + kGridStep * (std::floor((lo - kGridFirst) / kGridStep) + 1));
    const auto p = lit_observer(illuminant, lo), m = lit_observer(illuminant, (lo + hi) / 2),
               q = lit_observer(illuminant, hi);
    for (int k = 0; k < 3; ++k) sum[k] += (hi - lo) / 6 * (p[k] + 4 * m[k] + q[k]);
    lo = hi;
  }
  return sum;
}

std::string nm(double w) { return util::shortest_number(w) + " nm"; }

}  // namespace

std::string_view name(Illuminant illuminant) {
  return illuminant == Illuminant::kD65 ? "D65" : "E";
}

std::optional<Illuminant> parse_illuminant(std::string_view s) {
  if (util::iequals(s, "D65")) return Illuminant::kD65;
  if (util::iequals(s, "E")) return Illuminant::kE;
  return std::nullopt;
}

std::array<double, 3> observer(double wavelength) {
  const auto g = locate(wavelength);
  if (!g) return {0, 0, 0};
  const auto &a = kCie1931[g->row], &b = kCie1931[g->row + 1];
  return {lerp(a.x, b.x, g->t), lerp(a.y, b.y, g->t), lerp(a.z, b.z, g->t)};
}

double illuminant_power(Illuminant illuminant, double wavelength) {
  if (illuminant == Illuminant::kE) return 1;
  const auto g = locate(wavelength);
  return g ? lerp(kD65[g->row], kD65[g->row + 1], g->t) : 0;
}

std::array<double, 3> white(Illuminant illuminant) {
  const auto w = lit_integral(illuminant, kGridFirst, kGridLast);
  return {w[0] / w[1], 1, w[2] / w[1]};
}

SpectralWeights spectral_weights(std::span<const double> wavelengths, Illuminant illuminant) {
  const std::size_t n = wavelengths.size();
  if (n < 2)
    throw DataError("a spectrum of " + std::to_string(n) +
                    (n == 1 ? " wavelength (" + nm(wavelengths[0]) + ")" : " wavelengths") +
                    " has no colour: integrating over wavelengths takes two or more");
  for (std::size_t j = 1; j < n; ++j)
    if (!(wavelengths[j] > wavelengths[j - 1]))
      throw DataError("the wavelengths do not increase: " + nm(wavelengths[j]) + " follows " +
                      nm(wavelengths[j - 1]));
  const double lo = std::max(wavelengths.front(), kGridFirst);
  const double hi = std::min(wavelengths.back(), kGridLast);
  if (!(lo < hi))
    throw DataError("the wavelengths " + util::shortest_number(wavelengths.front()) + ".." +
                    nm(wavelengths.back()) + " lie outside the CIE observer's " +
                    util::shortest_number(kGridFirst) + ".." + nm(kGridLast) +
                    ": the data has no colour");

  SpectralWeights out;
  out.weights.assign(3 * n, 0.0);
  for (std::size_t j = 1; j < n; ++j)
    out.widest_step = std::max(out.widest_step, wavelengths[j] - wavelengths[j - 1]);

  // Each piece between the data's neighbours j, j + 1 and the table's rows:
  // there the data is linear (the hat functions of j and j + 1), and so
  // are S and the observer, so that Simpson's rule on the cubic product is
  // exact.
  const auto full = lit_integral(illuminant, kGridFirst, kGridLast);
  const double norm = full[1];
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double a = std::max(wavelengths[j], lo), b = std::min(wavelengths[j + 1], hi);
    if (!(a < b)) continue;
    const double width = wavelengths[j + 1] - wavelengths[j];
    for (double p = a; p < b;) {
      const double next_row =
          kGridFirst + kGridStep * (std::floor((p - kGridFirst) / kGridStep) + 1);
      const double q = std::min(b, next_row);
      const double at[3] = {p, (p + q) / 2, q};
      const double simpson[3] = {1, 4, 1};
      for (int s = 0; s < 3; ++s) {
        const auto c = lit_observer(illuminant, at[s]);
        const double w = (q - p) / 6 * simpson[s] / norm;
        const double right = (at[s] - wavelengths[j]) / width;  // hat of j + 1
        for (int k = 0; k < 3; ++k) {
          out.weights[k * n + j] += w * c[k] * (1 - right);
          out.weights[k * n + j + 1] += w * c[k] * right;
        }
      }
      p = q;
    }
  }
  const auto inside = lit_integral(illuminant, lo, hi);
  for (int k = 0; k < 3; ++k) out.missing[k] = full[k] > 0 ? 1 - inside[k] / full[k] : 0;
  return out;
}

}  // namespace alta::color
