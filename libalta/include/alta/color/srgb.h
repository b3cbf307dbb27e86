// Linear sRGB and CIE XYZ: IEC 61966-2-1:1999's matrix (Rec. 709
// primaries, D65 white) and its inverse. Values stay linear: the transfer
// function that encodes them for a display is image/tone_map.h's.
#pragma once

#include <array>

namespace alta::color {

using Matrix3 = std::array<std::array<double, 3>, 3>;  // [row][column]

// XYZ to linear sRGB, the four-decimal matrix of IEC 61966-2-1:1999
// (clause 5.2), as the standard gives it.
const Matrix3& xyz_to_srgb();
// Linear sRGB to XYZ: the exact inverse of xyz_to_srgb(), so that a round
// trip returns the values it started from (the standard's own inverse,
// rounded to four decimals, inverts it only to about 1e-4).
const Matrix3& srgb_to_xyz();

}  // namespace alta::color
