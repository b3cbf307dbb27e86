// Writing doubles in the shortest form that reads back to the same value,
// so that text formats are lossless and as short as they can be.
#pragma once

#include <charconv>
#include <string>

namespace alta::io {

// Longest output of format_shortest: sign, 17 digits, point, exponent.
inline constexpr std::size_t kMaxFormattedDouble = 32;

// Writes x at p and returns the end.
inline char* format_shortest(char* p, double x) {
  return std::to_chars(p, p + kMaxFormattedDouble, x).ptr;
}

inline std::string format_double(double x) {
  char buf[kMaxFormattedDouble];
  return std::string(buf, format_shortest(buf, x));
}

}  // namespace alta::io
