#pragma once
// Unit conversions at the input/output boundary: SI and radians inside,
// degrees in files, options and columns named `_deg` (STYLE.md).

#include <numbers>

namespace steadyturn::io {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// 1 m/s = 3.6 km/h (3600 s/h over 1000 m/km).
inline constexpr double kKmhPerMps = 3.6;

constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad / kRadPerDeg; }

}  // namespace steadyturn::io
