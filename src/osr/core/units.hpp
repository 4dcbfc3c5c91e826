#pragma once
// Units, once. SI inside (metres, radians, seconds); degrees and millimetres only where a user
// reads or writes them, converted here.

#include <numbers>

namespace osr {

inline constexpr double kDeg = std::numbers::pi / 180.0;  // one degree in radians
inline constexpr double kMm = 1e-3;                       // one millimetre in metres

constexpr double deg_to_rad(double degrees) { return degrees * kDeg; }
constexpr double rad_to_deg(double radians) { return radians / kDeg; }

}  // namespace osr
