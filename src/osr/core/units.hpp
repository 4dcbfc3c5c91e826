#pragma once
// Units, once. SI inside (metres, radians, seconds); degrees only where a user reads or
// writes them, converted with kDeg.

namespace osr {

// π spelled out rather than std::numbers::pi: the ROS 1 bridge (src/osr/ros) compiles as C++17,
// because ROS 1's message headers do not compile as C++20, and it includes this header.
inline constexpr double kDeg = 3.14159265358979323846 / 180.0;  // one degree in radians

}  // namespace osr
