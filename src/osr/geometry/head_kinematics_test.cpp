#include "osr/geometry/head_kinematics.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "osr/geometry/rotation.hpp"

namespace osr::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(HeadKinematicsTest, PulsesToAnglesFollowGearingZeroAndDirection) {
  MotorAxis m;
  m.steps_per_revolution = 200;
  m.microsteps = 4;
  m.gear_ratio = 5;  // 4000 pulses per head turn
  m.zero_pulses = 100;
  EXPECT_DOUBLE_EQ(m.angle_from_pulses(100), 0.0);
  EXPECT_NEAR(m.angle_from_pulses(1100), kPi / 2.0, 1e-12);  // 1000 pulses = quarter turn
  EXPECT_NEAR(m.angle_from_pulses(-900), -kPi / 2.0, 1e-12);
  m.direction = -1;
  EXPECT_NEAR(m.angle_from_pulses(1100), -kPi / 2.0, 1e-12);
  EXPECT_EQ(m.pulses_from_angle(-kPi / 2.0), 1100);
}

TEST(HeadKinematicsTest, PulsesRoundTripThroughAngles) {
  HeadKinematics head;
  head.tilt.direction = -1;
  head.roll.zero_pulses = -37;
  for (std::int64_t p = -5000; p <= 5000; p += 333) {
    const MotorPulses pulses{p, -p / 2, p / 3};
    const MotorPulses back = head.pulses_from_angles(head.angles_from_pulses(pulses));
    EXPECT_EQ(back.pan, pulses.pan);
    EXPECT_EQ(back.tilt, pulses.tilt);
    EXPECT_EQ(back.roll, pulses.roll);
  }
}

TEST(HeadKinematicsTest, RobotFromLrfIsEq2PlusPivot) {
  HeadKinematics head;
  head.pivot_in_robot = {0.1, 0.0, 0.4};
  const MotorAngles a{0.2, 0.3, -0.1};
  const Transform h = head.robot_from_lrf(a);
  EXPECT_TRUE(h.linear().isApprox(rotation_zyx(0.2, 0.3, -0.1), 1e-12));
  EXPECT_TRUE(h.translation().isApprox(head.pivot_in_robot, 1e-12));
  // The LRF's forward point tips below the pivot when the head tilts nose down.
  const Eigen::Vector3d ahead = h * Eigen::Vector3d(1.0, 0.0, 0.0);
  EXPECT_LT(ahead.z(), head.pivot_in_robot.z());
  // An offset LRF swings with the head.
  head.lrf_from_pivot_offset = {0.05, 0.0, 0.0};
  EXPECT_TRUE(head.robot_from_lrf(MotorAngles{kPi / 2, 0, 0})
                  .translation()
                  .isApprox(Eigen::Vector3d(0.1, 0.05, 0.4), 1e-12));
}

TEST(HeadKinematicsTest, ValidateNamesTheBadField) {
  HeadKinematics head;
  EXPECT_EQ(head.validate(), "");
  head.tilt.gear_ratio = 0;
  EXPECT_EQ(head.validate(), "tilt: gear_ratio must be > 0");
  head.tilt.gear_ratio = 1;
  head.pan.direction = 2;
  EXPECT_EQ(head.validate(), "pan: direction must be 1 or -1");
}

TEST(HeadKinematicsTest, LimitsAreChecked) {
  HeadKinematics head;
  head.tilt.min_angle = -0.2;
  head.tilt.max_angle = 0.8;
  EXPECT_TRUE(head.within_limits({0, 0.5, 0}));
  EXPECT_FALSE(head.within_limits({0, 0.9, 0}));
}

}  // namespace
}  // namespace osr::geometry
