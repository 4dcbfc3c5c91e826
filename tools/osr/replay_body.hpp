#pragma once
// The robot body of a replay (`osr demo --replay`): recorded data has no robot, so this body
// stands still and refuses every motion with a logged reason instead of pretending it moved.
// Its clock is the head's (a refused drive lets the asked time pass on the recording, so a
// loop waiting for the base still ends). Odometry stays at the origin: the recording's Σr.

#include <string>
#include <vector>

#include "osr/head/sensor_head.hpp"
#include "osr/robot/robot_body.hpp"

namespace osr::tools {

class ReplayBody : public robot::RobotBody {
 public:
  // `why` ends every refusal: a recording by default; `osr ros --head hw --pipeline` runs the
  // real head without a robot.
  ReplayBody(const robot::RobotConfig& config, head::SensorHead& clock,
             std::string why = "recorded data, no robot to move")
      : config_(config), clock_(clock), why_(std::move(why)) {}

  const robot::RobotConfig& config() const override { return config_; }
  robot::Pose2d odometry() const override { return {}; }
  robot::Duration drive(double v, double omega, robot::Duration duration) override;
  void stop() override {}
  robot::ArmJoints arm_joints(robot::Side) const override { return {}; }
  std::optional<robot::Duration> move_arm(robot::Side side, const robot::ArmJoints& q) override;
  robot::Duration set_hand_opening(robot::Side side, double opening_m) override;
  double hand_opening(robot::Side) const override { return 0.0; }
  cv::Mat grab_hand_eye(robot::Side) override { return {}; }  // no hand camera recorded
  double strain_gauge(robot::Side) const override { return 0.0; }
  bool magnetic(robot::Side) const override { return false; }
  robot::Duration release_into_bin(robot::Side side, robot::Bin bin) override;
  // No safety scanner in the recording: an empty scan (nobody seen, nothing moves anyway).
  robot::SafetyScan safety_scan() override { return {}; }

  // Every refused motion, in order: "t=12.3 s drive v=0.25 m/s: refused (recorded data …)".
  const std::vector<std::string>& refusals() const { return refusals_; }

 private:
  void refuse(const std::string& what);

  robot::RobotConfig config_;
  head::SensorHead& clock_;
  std::string why_;
  std::vector<std::string> refusals_;
};

}  // namespace osr::tools
