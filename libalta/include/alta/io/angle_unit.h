// The unit a text file writes its angles in. Foreign text formats (ASTM,
// lab tables) rarely say, so their readers are told.
#pragma once

#include <string>
#include <string_view>

namespace alta::io {

enum class AngleUnit { kRadians, kDegrees };

// Angles of a direction need no more than 2 pi; the slack allows for the
// rounding of files that print them to a few decimals (Cornell's: six).
inline constexpr double kRadiansLimit = 2 * 3.14159265358979323846 + 1e-3;

// A warning when a file's largest absolute angle (as written) does not
// look like the unit it was read in: all within 2 pi read as degrees, or
// beyond 2 pi read as radians; "" when it does. `file` names the input
// ("the file", "the table").
std::string angle_unit_doubt(double largest_angle, AngleUnit unit, std::string_view file);

}  // namespace alta::io
