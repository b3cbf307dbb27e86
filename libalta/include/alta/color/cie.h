// Colour from spectra: the CIE 1931 2-degree observer, the illuminants a
// reflectance is seen under, and the weights that turn values sampled at a
// dataset's wavelengths into CIE XYZ.
//
// A BRDF per wavelength, f(lambda) in 1/sr, has a colour only under some
// light S. alta's colour of it is
//
//   X = integral f S x-bar dlambda / integral S y-bar dlambda
//
// (Y, Z likewise with y-bar, z-bar), the numerator over the data's
// wavelengths, the denominator over the observer's 360..830 nm: a
// constant spectrum f = c over 360..830 nm has Y = c, and under D65 the
// sRGB colour (c, c, c). The CIE's tables are at 5 nm (tables.cpp names
// them); between their rows the observer and D65 are linear, as CIE 15
// interpolates them.
//
// The data's spectrum is taken as linear between its wavelengths and zero
// outside their range. The integral of that product of piecewise-linear
// functions is computed exactly (Simpson's rule on every interval between
// the data's wavelengths and the table's rows, exact for the cubic the
// product is there), so that no resampling to a coarser or finer grid
// adds an error of its own, whatever the data's spacing: 10 nm, 412.5 nm
// steps or irregular ones.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace alta::color {

// D65: CIE standard daylight, sRGB's white. E: equal energy, S = 1.
enum class Illuminant { kD65, kE };

std::string_view name(Illuminant illuminant);                    // "D65", "E"
std::optional<Illuminant> parse_illuminant(std::string_view s);  // any case

// The range of the observer's table, nm.
inline constexpr double kObserverFirst = 360, kObserverLast = 830;

// x-bar, y-bar, z-bar at a wavelength (nm): the table's rows, linear
// between them, zero outside 360..830 nm.
std::array<double, 3> observer(double wavelength);
// S at a wavelength: D65's table (100 at 560 nm), linear between rows and
// zero outside 360..830 nm; E is 1 everywhere.
double illuminant_power(Illuminant illuminant, double wavelength);
// The colour of the perfect reflector (f = 1 everywhere) under an
// illuminant: (X, 1, Z).
std::array<double, 3> white(Illuminant illuminant);

struct SpectralWeights {
  // weights[k * n + j]: the part of channel k (X, Y, Z) that the value at
  // wavelength j contributes per unit, n the number of wavelengths. All
  // are >= 0.
  std::vector<double> weights;
  // Per X, Y, Z: the share of the white's value that lies outside the
  // wavelengths' range, missing from every colour made with these
  // weights (0 when the range covers 360..830 nm).
  std::array<double, 3> missing{};
  // The widest step between neighbouring wavelengths, nm.
  double widest_step = 0;
};

// Throws DataError when there are fewer than two wavelengths, when they do
// not increase, or when their range misses 360..830 nm.
SpectralWeights spectral_weights(std::span<const double> wavelengths, Illuminant illuminant);

}  // namespace alta::color
