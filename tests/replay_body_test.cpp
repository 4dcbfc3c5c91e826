// ReplayBody (osr demo --replay's robot): it stands at the origin, refuses every motion with a
// logged reason, and lets a refused drive's time pass on the head's clock.

#include "replay_body.hpp"

#include <gtest/gtest.h>

#include "osr/io/head_config.hpp"

namespace osr::tools {
namespace {

// A head that only keeps time (the replay's clock).
class ClockHead : public head::SensorHead {
 public:
  const geometry::HeadGeometry& geometry() const override { return geometry_; }
  const UrgParameters& urg() const override { return urg_; }
  head::Duration now() const override { return now_; }
  void wait(head::Duration d) override { now_ += d; }
  geometry::MotorAngles angles() const override { return {}; }
  std::optional<head::Duration> move_to(const geometry::MotorAngles&) override {
    return head::Duration(0);
  }
  head::StereoFrame grab_stereo() override { return {}; }
  lrf::RawScanLine scan() override { return {}; }

 private:
  geometry::HeadGeometry geometry_ = io::default_head_geometry();
  UrgParameters urg_;
  head::Duration now_{0};
};

TEST(ReplayBodyTest, StandsStillRefusesEveryMotionAndLetsADrivesTimePass) {
  ClockHead head;
  const robot::RobotConfig config;
  ReplayBody body(config, head);
  EXPECT_TRUE(body.config().grasp_position == config.grasp_position);

  const robot::Duration two_s = std::chrono::seconds(2);
  EXPECT_EQ(body.drive(0.25, 0.1, two_s), two_s);
  EXPECT_EQ(head.now(), two_s);  // the recording runs on while the drive is refused
  const robot::Pose2d at = body.odometry();
  EXPECT_EQ(at.x, 0.0);
  EXPECT_EQ(at.y, 0.0);
  EXPECT_EQ(at.theta, 0.0);

  robot::ArmJoints q{};
  q[0] = 0.5;
  EXPECT_EQ(body.move_arm(robot::Side::kRight, q), std::nullopt);
  EXPECT_EQ(body.arm_joints(robot::Side::kRight), robot::ArmJoints{});
  EXPECT_EQ(body.set_hand_opening(robot::Side::kLeft, 0.08), robot::Duration(0));
  EXPECT_EQ(body.hand_opening(robot::Side::kLeft), 0.0);
  EXPECT_EQ(body.release_into_bin(robot::Side::kRight, robot::Bin::kSteelCans), robot::Duration(0));
  EXPECT_TRUE(body.grab_hand_eye(robot::Side::kRight).empty());
  EXPECT_TRUE(body.safety_scan().range_m.empty());

  const std::vector<std::string>& r = body.refusals();
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].rfind("t=0.00 s drive v=0.25 m/s omega=0.10 rad/s: refused", 0), 0u) << r[0];
  EXPECT_EQ(r[1].rfind("t=2.00 s move the right arm: refused", 0), 0u) << r[1];
  EXPECT_NE(r[2].find("open the left hand to 0.080 m"), std::string::npos) << r[2];
  EXPECT_NE(r[3].find("release the right hand into steel_cans"), std::string::npos) << r[3];
  for (const std::string& line : r) EXPECT_NE(line.find("recorded data"), std::string::npos);
}

}  // namespace
}  // namespace osr::tools
