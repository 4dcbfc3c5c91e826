#include "osr/app/scan_eval.hpp"

#include <gtest/gtest.h>

#include "osr/io/head_config.hpp"

namespace osr::app {
namespace {

TEST(ScanEvalTest, TruthOfASimulatedSceneFollowsTheRobotPose) {
  const sim::Scene scene = sim::make_street_scene(1);
  geometry::Transform world_from_robot = geometry::Transform::Identity();
  world_from_robot.translate(Eigen::Vector3d(1.0, 0.5, 0.0));
  const cloud::ScanTruth t = scan_truth(scene, world_from_robot);
  ASSERT_EQ(t.objects.size(), scene.litter.size());
  EXPECT_NEAR(t.floor_normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(t.floor_offset, 0.0, 1e-12);
  for (std::size_t k = 0; k < t.objects.size(); ++k) {
    const Eigen::Vector3d c = scene.litter[k].centre_world() - Eigen::Vector3d(1.0, 0.5, 0.0);
    EXPECT_LT((t.objects[k].center - c).norm(), 1e-12);
    EXPECT_EQ(t.objects[k].label, cloud::kLabelObjectBase + k);
    EXPECT_EQ(t.objects[k].standing, scene.litter[k].standing);
  }
}

}  // namespace
}  // namespace osr::app
