// The CIE tables behind alta/color/ (tables.cpp says where each comes
// from), on one grid: 360, 365, ..., 830 nm.
#pragma once

#include <array>
#include <cstddef>

namespace alta::color::detail {

inline constexpr double kGridFirst = 360, kGridStep = 5;
inline constexpr std::size_t kCmfRows = 95;  // 360..830 nm
inline constexpr double kGridLast = kGridFirst + kGridStep * (kCmfRows - 1);

struct CmfRow {
  double x, y, z;
};

extern const std::array<CmfRow, kCmfRows> kCie1931;
extern const std::array<double, kCmfRows> kD65;

}  // namespace alta::color::detail
