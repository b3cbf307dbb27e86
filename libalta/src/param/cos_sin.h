// The cosine and sine of one angle together, for the inner loops of the
// conversions to directions. The C library's functions are correctly
// rounded to within an ulp; g++ merges the pair into one sincos call.
#pragma once

#include <cmath>

namespace alta::param::detail {

// A rotation by an angle, as its cosine and sine.
struct Turn {
  double c, s;
};

inline Turn cos_sin(double x) { return {std::cos(x), std::sin(x)}; }

}  // namespace alta::param::detail
