// The unit a text file writes its angles in. Foreign text formats (ASTM,
// lab tables) rarely say, so their readers are told.
#pragma once

namespace alta::io {

enum class AngleUnit { kRadians, kDegrees };

}  // namespace alta::io
