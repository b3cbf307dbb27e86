#include "alta/image/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace alta::image {
namespace {

// 10^k, correctly rounded (as the decimal "1e<k>" reads).
double power_of_ten(int k) { return std::strtod(("1e" + std::to_string(k)).c_str(), nullptr); }

// m * 10^p, correctly rounded for the small integers m of ticks: a
// quotient by an exact power of ten when p < 0, so that 3 * 0.1 is 0.3.
double decimal(long long m, int p) {
  if (p >= 0) return static_cast<double>(m) * power_of_ten(p);
  return static_cast<double>(m) / power_of_ten(-p);
}

// The ticks' round values on a linear scale: multiples of the smallest
// step 1, 2 or 5 times 10^p with at most `most` of them inside (lo, hi),
// with the exponent p of the step's last digit.
struct Round {
  double value;
  int significant;
};

std::vector<Round> linear_values(double lo, double hi, int most) {
  std::vector<Round> out;
  if (most <= 0) return out;
  const double raw = (hi - lo) / (most + 1);
  int p = static_cast<int>(std::floor(std::log10(raw)));
  for (int attempt = 0; attempt < 64; ++attempt, ++p)
    for (int m : {1, 2, 5}) {
      const double step = decimal(m, p);
      if (step < raw * (1 - 1e-12)) continue;
      const double first = std::ceil(lo / step), last = std::floor(hi / step);
      if (!(last - first + 1 <= most + 2)) continue;  // both ends may be multiples
      out.clear();
      for (double k = first; k <= last; ++k) {
        const double v = decimal(static_cast<long long>(k) * m, p);
        if (v <= lo || v >= hi) continue;
        const int digits =
            v == 0 ? 1 : static_cast<int>(std::floor(std::log10(std::abs(v)))) - p + 1;
        out.push_back({v, std::max(digits, 1)});
      }
      if (static_cast<int>(out.size()) <= most) return out;
    }
  out.clear();
  return out;
}

std::vector<Round> log_values(double lo, double hi, int most) {
  std::vector<Round> out;
  if (most <= 0) return out;
  const int first = static_cast<int>(std::floor(std::log10(lo))) - 1;
  const int last = static_cast<int>(std::ceil(std::log10(hi))) + 1;
  std::vector<int> decades;
  for (int k = first; k <= last; ++k) {
    const double v = power_of_ten(k);
    if (v > lo && v < hi) decades.push_back(k);
  }
  if (decades.size() < 3) {
    for (int k = first; k <= last; ++k)
      for (int m : {1, 2, 5}) {
        const double v = decimal(m, k);
        if (v > lo && v < hi) out.push_back({v, 1});
      }
    if (static_cast<int>(out.size()) <= most) return out;
    out.clear();
  }
  for (int every : {1, 2, 5, 10, 20, 50, 100}) {
    out.clear();
    for (int k : decades)
      if (k % every == 0) out.push_back({power_of_ten(k), 1});
    if (static_cast<int>(out.size()) <= most) return out;
  }
  out.clear();
  return out;
}

}  // namespace

std::string format_label(double v, int significant) {
  if (v == 0) return "0";
  significant = std::clamp(significant, 1, 17);
  const double a = std::abs(v);
  char buf[64];
  std::string s;
  if (a >= 1e-3 && a < 1e4) {
    const int magnitude = static_cast<int>(std::floor(std::log10(a)));
    const int decimals = std::max(0, significant - 1 - magnitude);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    s = buf;
    if (s.find('.') != std::string::npos) {
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
  }
  std::snprintf(buf, sizeof buf, "%.*e", significant - 1, v);
  s = buf;
  const auto e = s.find('e');
  std::string mantissa = s.substr(0, e);
  if (mantissa.find('.') != std::string::npos) {
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  const int exponent = std::atoi(s.c_str() + e + 1);
  return mantissa + "e" + std::to_string(exponent);
}

std::vector<Tick> choose_ticks(const Scale& scale, int max_ticks, double min_gap) {
  const double lo = scale.lo, hi = scale.hi;
  if (!(lo < hi)) return {{lo, scale.position(lo), format_label(lo, 3)}};
  // The ends, with as many digits as tell them apart.
  int digits = 3;
  while (digits < 17 && format_label(lo, digits) == format_label(hi, digits)) ++digits;
  std::vector<Tick> ticks = {{lo, 0, format_label(lo, digits)}};
  const int most = std::max(0, max_ticks - 2);
  for (const Round& r : scale.log ? log_values(lo, hi, most) : linear_values(lo, hi, most)) {
    const double t = scale.position(r.value);
    if (t < min_gap || t > 1 - min_gap || t - ticks.back().position < min_gap) continue;
    ticks.push_back({r.value, t, format_label(r.value, r.significant)});
  }
  ticks.push_back({hi, 1, format_label(hi, digits)});
  return ticks;
}

}  // namespace alta::image
