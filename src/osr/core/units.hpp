#pragma once
// Units, once. SI inside (metres, radians, seconds); degrees only where a user reads or
// writes them, converted with kDeg.

#include <numbers>

namespace osr {

inline constexpr double kDeg = std::numbers::pi / 180.0;  // one degree in radians

}  // namespace osr
