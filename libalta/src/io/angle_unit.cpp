#include "alta/io/angle_unit.h"

#include "alta/io/number_format.h"

namespace alta::io {

std::string angle_unit_doubt(double largest_angle, AngleUnit unit, std::string_view file) {
  const std::string largest = format_double(largest_angle);
  if (unit == AngleUnit::kDegrees && largest_angle <= kRadiansLimit)
    return "every angle is within 2 pi (the largest is " + largest + "): " + std::string(file) +
           " may be in radians, which were read as degrees";
  if (unit == AngleUnit::kRadians && largest_angle > kRadiansLimit)
    return "an angle is " + largest + ", beyond 2 pi: " + std::string(file) +
           " may be in degrees, which were read as radians";
  return "";
}

}  // namespace alta::io
