#pragma once
// The small vocabulary every robot header shares: which arm, which bin, an arm's joints.

#include <array>

namespace osr::robot {

enum class Side { kLeft, kRight };
// The chapter sorts cans from bottles with the magnetic sensor: steel cans into one bin, the
// rest (aluminium cans, PET bottles) into the other.
enum class Bin { kSteelCans, kOther };

const char* to_string(Side side);  // "left", "right"
const char* to_string(Bin bin);    // "steel_cans", "other"

// Joint angles of one arm, rad: q[0] shoulder yaw, q[1] shoulder pitch, q[2] elbow pitch,
// q[3] wrist pitch, q[4] the wrist roll θ_hr5 (arm_kinematics.hpp has the conventions).
using ArmJoints = std::array<double, 5>;

}  // namespace osr::robot
