// osr ros --pipeline's publishing (tools/osr/ros_pipeline.hpp): the /osr/state line of an event,
// which events are state changes, and the markers at the end of a state's work.

#include "ros_pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "osr/geometry/standard_pose.hpp"
#include "osr/io/head_config.hpp"
#include "osr/pipeline/target_geometry.hpp"

namespace osr::tools {
namespace {

using pipeline::EventKind;
using pipeline::Outcome;
using pipeline::State;

TEST(RosPipelineTest, AStateLineSaysTheNewStateAndWhy) {
  const pipeline::Event e{
      EventKind::kTransition, 12.5, State::kSearch, State::kConfirm, Outcome::kDetected,
      "a \"box\" at 0.9",     2};
  const nlohmann::json j = nlohmann::json::parse(state_line(e));
  EXPECT_EQ(j["state"], "confirm");
  EXPECT_EQ(j["from"], "search");
  EXPECT_EQ(j["outcome"], "detected");
  EXPECT_EQ(j["kind"], "transition");
  EXPECT_EQ(j["reason"], "a \"box\" at 0.9");
  EXPECT_EQ(j["target"], 2);
  EXPECT_DOUBLE_EQ(j["time_s"].get<double>(), 12.5);
  const nlohmann::json start = nlohmann::json::parse(start_line(State::kSearch, 0.25));
  EXPECT_EQ(start["state"], "search");
  EXPECT_DOUBLE_EQ(start["time_s"].get<double>(), 0.25);
}

TEST(RosPipelineTest, AnEmptySearchViewIsNoStateChangeASafetyStopIs) {
  pipeline::Event e{
      EventKind::kTransition, 1.0, State::kSearch, State::kSearch, Outcome::kNothingFound, "", -1};
  EXPECT_FALSE(is_state_change(e));
  e.to = State::kConfirm;
  EXPECT_TRUE(is_state_change(e));
  e = {EventKind::kSafetyStop, 1.0, State::kApproach, State::kApproach, Outcome::kTimeout, "", 0};
  EXPECT_TRUE(is_state_change(e));
}

class StageMarkersTest : public ::testing::Test {
 protected:
  pipeline::TargetRecord measured(const Eigen::Vector3d& centre, const robot::Pose2d& from) {
    pipeline::TargetRecord t;
    cloud::BottlePosture b;
    b.center = centre;
    b.axis = Eigen::Vector3d::UnitX();
    b.radius = 0.04;
    b.length = 0.24;
    t.posture = b;
    t.measured_from = from;
    return t;
  }
  geometry::HeadGeometry head_ = io::default_head_geometry();
  geometry::MotorAngles angles_ = geometry::kStandardHeadAngles;
};

TEST_F(StageMarkersTest, MeasuredBottlesFollowTheOdometryCollectedOnesVanish) {
  pipeline::PipelineRun run;
  run.targets.push_back(measured({1.0, 0.0, 0.03}, {}));  // measured at the origin
  run.targets.push_back(measured({2.0, 0.0, 0.03}, {}));
  run.targets.back().collected = true;
  pipeline::StageView v;
  v.state = State::kApproach;
  v.odometry = {0.5, 0.0, M_PI / 2};  // the robot drove 0.5 m and turned left
  const ros::MarkerSet set = stage_markers(v, run, head_, angles_, 0.03);
  ASSERT_EQ(set.bottles.size(), 1u);
  const cloud::BottlePosture& b = set.bottles[0].posture;
  EXPECT_NEAR(b.center.x(), 0.0, 1e-12);  // now on its right
  EXPECT_NEAR(b.center.y(), -0.5, 1e-12);
  EXPECT_NEAR(b.center.z(), 0.03, 1e-12);
  EXPECT_TRUE(b.axis.isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_EQ(set.bottles[0].label, "target 0: lying r=40mm l=240mm");
  EXPECT_TRUE(set.points.empty());
}

TEST_F(StageMarkersTest, ThePursuedTargetAndASearchDetectionArePoints) {
  pipeline::PipelineRun run;
  pipeline::TargetRecord t;
  t.track_point = Eigen::Vector3d(1.2, 0.1, 0.03);
  t.centre_odom = {1.2, 0.1};
  run.targets.push_back(t);
  pipeline::StageView v;
  v.state = State::kTrack;
  v.target = &run.targets[0];
  v.target_index = 0;
  ros::MarkerSet set = stage_markers(v, run, head_, angles_, 0.03);
  ASSERT_EQ(set.points.size(), 1u);
  EXPECT_EQ(set.points[0].kind, ros::MarkedPoint::Kind::kTarget);
  EXPECT_TRUE(set.points[0].position.isApprox(Eigen::Vector3d(1.2, 0.1, 0.03), 1e-12));
  EXPECT_EQ(set.points[0].label, "target 0: track");

  run.targets[0].cause = pipeline::FailureCause::kLost;  // given up: no longer pursued
  EXPECT_TRUE(stage_markers(v, run, head_, angles_, 0.03).points.empty());

  pipeline::StageView search;
  search.state = State::kSearch;
  search.outcome = Outcome::kDetected;
  search.box = cv::Rect2d(300, 300, 40, 20);  // centre (320, 310)
  set = stage_markers(search, run, head_, angles_, 0.03);
  ASSERT_EQ(set.points.size(), 1u);
  EXPECT_EQ(set.points[0].kind, ros::MarkedPoint::Kind::kDetection);
  const auto expected = pipeline::ground_point(head_, angles_, {320, 310}, 0.03);
  ASSERT_TRUE(expected);
  EXPECT_TRUE(set.points[0].position.isApprox(*expected, 1e-12));
}

}  // namespace
}  // namespace osr::tools
