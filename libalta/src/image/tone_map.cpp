#include "alta/image/tone_map.h"

#include <algorithm>
#include <cmath>

namespace alta::image {

double srgb_encode(double linear) {
  if (!(linear > 0)) return 0;  // NaN too
  if (linear >= 1) return 1;
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

double srgb_decode(double encoded) {
  if (!(encoded > 0)) return 0;
  if (encoded >= 1) return 1;
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

std::uint8_t to_8bit(double encoded) {
  if (!(encoded > 0)) return 0;
  if (encoded >= 1) return 255;
  return static_cast<std::uint8_t>(std::floor(255 * encoded + 0.5));
}

double Scale::position(double v) const {
  if (std::isnan(v)) return 0;
  if (lo == hi) return v < lo ? 0 : v > hi ? 1 : 0.5;
  double t;
  if (log) {
    if (!(v > 0)) return 0;
    // Logarithms of each, not of the ratio, which may overflow.
    t = (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo));
  } else {
    t = (v - lo) / (hi - lo);
  }
  return std::clamp(t, 0.0, 1.0);
}

double Scale::value_at(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  if (t == 0) return lo;
  if (t == 1) return hi;
  if (log) return std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo)));
  return lo + t * (hi - lo);
}

}  // namespace alta::image
