// From a value to the 8-bit code a display shows.
//
// A Scale maps a range of values [lo, hi] onto [0, 1], linearly or by
// logarithm, clamping what lies outside; the result is the light a display
// is to emit, as a fraction of its white (for a preview) or a position in
// a colour map. sRGB's transfer function (IEC 61966-2-1:1999, the exact
// piecewise curve, not a gamma of 2.2) turns light into the encoded value
// an sRGB display expects, and to_8bit rounds that to the nearest of 256
// codes.
#pragma once

#include <cstdint>

namespace alta::image {

// IEC 61966-2-1: 12.92 L for L <= 0.0031308, 1.055 L^(1/2.4) - 0.055
// above; L is clamped to [0, 1] first (NaN gives 0).
double srgb_encode(double linear);
// The inverse: E / 12.92 for E <= 0.04045, ((E + 0.055) / 1.055)^2.4
// above, E clamped to [0, 1].
double srgb_decode(double encoded);
// The nearest of the 256 codes of [0, 1]: floor(255 e + 0.5), e clamped.
std::uint8_t to_8bit(double encoded);

// The relative luminance of linear sRGB (Rec. 709 primaries), as sRGB
// defines it: 0.2126 R + 0.7152 G + 0.0722 B.
inline double luminance(double r, double g, double b) {
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

struct Scale {
  double lo = 0, hi = 1;
  bool log = false;  // positions by log(v / lo) / log(hi / lo); lo, hi > 0

  // Where v lies: (v - lo) / (hi - lo), or log(v / lo) / log(hi / lo),
  // clamped to [0, 1]; on a log scale a v <= 0 is at 0. A scale of one
  // value (lo == hi) puts everything at 0.5. NaN gives 0.
  double position(double v) const;
  // The value at position t in [0, 1]: position's inverse.
  double value_at(double t) const;
};

}  // namespace alta::image
