#pragma once
// The head's standard pose, once: where the head looks when it grabs images of the street
// ahead (`osr sim scene`, the evaluations, the demo's default), β = 25° nose down, no pan or
// roll — the ground from about 0.5 m to 2 m ahead fills the cameras (chapter §3.1).

#include "osr/core/units.hpp"
#include "osr/geometry/head_kinematics.hpp"

namespace osr::geometry {

inline constexpr double kStandardTilt = 25.0 * kDeg;  // β, rad
inline constexpr MotorAngles kStandardHeadAngles{0.0, kStandardTilt, 0.0};

}  // namespace osr::geometry
