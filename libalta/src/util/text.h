// Small text helpers shared inside libalta.
#pragma once

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

namespace alta::util {

inline bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// x in the shortest form that reads back to it, for messages of the
// modules below io (whose number_format.h writes files).
inline std::string shortest_number(double x) {
  if (std::isnan(x)) return "nan";  // its sign means nothing
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

// A whole field of a text file read as a number (a leading '+' allowed, as
// C's strtod takes it), and what is wrong with it when it is not one.
enum class NumberField { kNumber, kNotANumber, kOutOfRange, kNotFinite };
inline NumberField read_number_field(std::string_view text, double& v) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range && ptr == e) return NumberField::kOutOfRange;
  if (ec != std::errc() || ptr != e) return NumberField::kNotANumber;
  return std::isfinite(v) ? NumberField::kNumber : NumberField::kNotFinite;
}
inline std::string_view problem_of(NumberField f) {
  switch (f) {
    case NumberField::kNumber:
      break;
    case NumberField::kNotANumber:
      return "is not a number";
    case NumberField::kOutOfRange:
      return "is out of range";
    case NumberField::kNotFinite:
      return "is not a finite number";
  }
  return "";
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Length of the well-formed UTF-8 sequence at s[i], or 0 (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF).
inline std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                  : c >= 0xe0 && c <= 0xef ? 3
                  : c >= 0xf0 && c <= 0xf4 ? 4
                                           : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((b(i + k) & 0xc0) != 0x80) return 0;
  const unsigned char d = b(i + 1);
  if ((c == 0xe0 && d < 0xa0) || (c == 0xed && d > 0x9f) || (c == 0xf0 && d < 0x90) ||
      (c == 0xf4 && d > 0x8f))
    return 0;
  return n;
}

}  // namespace alta::util
