#include "osr/robot/grasp_sort_safety.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace osr::robot {
namespace {

TEST(GraspSortSafetyTest, StrainGaugeAboveThresholdConfirms) {
  const RobotConfig config;
  EXPECT_TRUE(grasp_confirmed(config, config.grip_force_threshold_n + 0.1));
  EXPECT_FALSE(grasp_confirmed(config, config.grip_force_threshold_n));
  EXPECT_FALSE(grasp_confirmed(config, NAN));
}

TEST(GraspSortSafetyTest, MagneticGoesToTheSteelCanBin) {
  EXPECT_EQ(sort_bin(true), Bin::kSteelCans);
  EXPECT_EQ(sort_bin(false), Bin::kOther);
  EXPECT_STREQ(to_string(Bin::kSteelCans), "steel_cans");
  EXPECT_STREQ(to_string(Side::kRight), "right");
}

TEST(GraspSortSafetyTest, PeopleWithinTheSafetyDistance) {
  const RobotConfig config;
  SafetyScan scan{{-0.1, 0.0, 0.1}, {NAN, 2.5, 3.0}, {}};
  EXPECT_FALSE(people_within(scan, 0.8));
  EXPECT_NEAR(*nearest_return(scan), 2.5, 1e-12);
  scan.range_m[0] = 0.6;
  EXPECT_TRUE(people_within(scan, 0.8));
  EXPECT_TRUE(safety_stop(config, scan));
  EXPECT_FALSE(people_within(SafetyScan{}, 0.8));
  EXPECT_FALSE(nearest_return(SafetyScan{}));
}

}  // namespace
}  // namespace osr::robot
