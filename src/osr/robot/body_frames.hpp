#pragma once
// The OSR-02's arm frames from its joint angles, for tf: robot → right_hand, robot → left_hand
// (the grasp point between the claw tips, arm_kinematics.hpp's hand frame) and each hand →
// its hand-eye camera (optical: z along the view, x right, y down; the config's mount).

#include <vector>

#include "osr/geometry/named_frame.hpp"
#include "osr/robot/robot_config.hpp"
#include "osr/robot/robot_types.hpp"

namespace osr::robot {

struct BodyFrameNames {
  std::string robot = "robot";
  std::string right_hand = "right_hand", left_hand = "left_hand";
  std::string right_hand_eye = "right_hand_eye", left_hand_eye = "left_hand_eye";
};

// Right hand, right hand-eye camera, left hand, left hand-eye camera, in that order.
std::vector<geometry::NamedFrame> body_frames(const RobotConfig& config, const ArmJoints& right,
                                              const ArmJoints& left,
                                              const BodyFrameNames& names = {});

}  // namespace osr::robot
