#include "osr/eval/scan_evaluation.hpp"

#include <gtest/gtest.h>

#include "osr/cloud/cloud_test_util.hpp"

namespace osr::eval {
namespace {

TEST(ScanEvaluationTest, PerfectMeasurementScoresPerfectlyAndAMissScoresAMiss) {
  synthetic::SyntheticScene scene;
  scene.planes.push_back(cloud::testing::tilted_floor(0.0));
  scene.cylinders.push_back(synthetic::lying_bottle(scene.planes[0], {1, 0, 0}, 0.3, 0.035, 0.2));
  scene.cylinders.push_back(synthetic::standing_bottle(scene.planes[0], {1, 0.5, 0}, 0.035, 0.2));
  PointGrid grid(4, 1);
  grid.points = {{1, 0, 0}, {2, 0, 0}, {1, 0, 0.05f}, {1, 1, 0}};
  grid.labels = {kLabelFloor, kLabelFloor, kLabelObjectBase, kLabelFloor};
  cloud::ScanMeasurement m;
  cloud::Plane floor;
  floor.inliers = {0, 1, 2};
  m.planes.planes.push_back(floor);
  m.floor = 0;
  cloud::ScanObject o;
  o.posture.center = scene.cylinders[0].center + Eigen::Vector3d(0.003, 0.004, 0);
  o.posture.axis = scene.cylinders[0].axis;
  o.posture.yaw = 0.3;
  m.objects.push_back(o);
  cloud::ScanObject far;
  far.posture.center = {3, 3, 0};
  m.objects.push_back(far);
  const SceneScore s = score_scan(scene, grid, m);
  EXPECT_TRUE(s.floor_found);
  EXPECT_EQ(s.floor_inliers, 3u);
  EXPECT_EQ(s.floor_true_positive, 2u);
  EXPECT_EQ(s.floor_truth, 3u);
  EXPECT_NEAR(s.floor_angle_error_deg, 0.0, 1e-6);
  ASSERT_EQ(s.bottles.size(), 2u);
  EXPECT_TRUE(s.bottles[0].detected);
  EXPECT_TRUE(s.bottles[0].pose_correct);
  EXPECT_NEAR(s.bottles[0].center_error, 0.005, 1e-9);
  EXPECT_NEAR(s.bottles[0].yaw_error_deg, 0.0, 1e-6);
  EXPECT_FALSE(s.bottles[1].detected);
  EXPECT_TRUE(s.bottles[1].truly_standing);
  EXPECT_EQ(s.unmatched_objects, 1u);
}

}  // namespace
}  // namespace osr::eval
