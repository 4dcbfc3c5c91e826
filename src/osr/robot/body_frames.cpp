#include "osr/robot/body_frames.hpp"

#include "osr/robot/arm_kinematics.hpp"

namespace osr::robot {

std::vector<geometry::NamedFrame> body_frames(const RobotConfig& config, const ArmJoints& right,
                                              const ArmJoints& left, const BodyFrameNames& names) {
  return {
      {names.robot, names.right_hand,
       forward_kinematics(config.right_arm, right).robot_from_hand()},
      {names.right_hand, names.right_hand_eye, config.right_arm.hand_eye.hand_from_camera},
      {names.robot, names.left_hand, forward_kinematics(config.left_arm, left).robot_from_hand()},
      {names.left_hand, names.left_hand_eye, config.left_arm.hand_eye.hand_from_camera},
  };
}

}  // namespace osr::robot
