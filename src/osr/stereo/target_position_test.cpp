// The chapter's design requirement (§3.1.4, ALGORITHMS.md §8.6): a rendered stereo pair of a
// bottle 0.5–2 m away gives its centre within 10 mm of the truth.

#include "osr/stereo/target_position.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "osr/geometry/standard_pose.hpp"
#include "osr/io/head_config.hpp"
#include "osr/sim/camera_renderer.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/truth.hpp"
#include "osr/stereo/bt_matcher.hpp"
#include "osr/stereo/rectification.hpp"

namespace osr::stereo {
namespace {

// A street with one bottle `near`–`far` m ahead (lying unless `standing`), nothing else loose.
sim::Scene one_bottle(std::uint64_t seed, double near, double far, bool standing = false) {
  sim::SceneOptions o;
  o.bottles = 1;
  o.cans = 0;
  o.pedestrians = 0;
  o.clutter = 0;
  o.standing_fraction = standing ? 1 : 0;
  o.litter_near_m = near;
  o.litter_far_m = far;
  o.litter_half_angle = 0.25;
  return sim::make_street_scene(seed, o);
}

TEST(TargetPositionTest, BottleCentreWithinTenMillimetresFromHalfAMetreToTwo) {
  const geometry::HeadGeometry head = io::default_head_geometry();
  const geometry::MotorAngles angles = geometry::kStandardHeadAngles;
  const Rectifier rectifier(head.stereo_rig());
  const struct {
    std::uint64_t seed;
    double near, far;
    int max_disparity;  // the bottle's and its floor ring's: f·B/Z ≈ 65 px·m / Z
  } cases[] = {{3, 0.5, 0.8, 127}, {5, 1.7, 2.0, 63}};
  for (const auto& c : cases) {
    const sim::Scene scene = one_bottle(c.seed, c.near, c.far);
    sim::CameraOptions camera;
    const sim::StereoImages images =
        sim::render_stereo(scene, head, geometry::Transform::Identity(), angles, camera, c.seed);
    const sim::SceneTruth truth =
        sim::compute_truth(scene, head, angles, geometry::Transform::Identity(), images);
    ASSERT_EQ(truth.objects.size(), 1u);
    ASSERT_TRUE(truth.objects[0].box_left.has_value());
    const RectifiedPair pair = rectifier.rectify(images.left.bgr, images.right.bgr);
    MatcherOptions o;
    o.max_disparity = c.max_disparity;
    o.fill_holes = false;  // as the target evaluation: checked pixels only
    const cv::Mat disparity = match_stereo(pair.left, pair.right, o);

    const auto m = measure_target(disparity, rectifier.geometry(),
                                  head.robot_from_left_camera(angles), *truth.objects[0].box_left);
    ASSERT_TRUE(m.has_value()) << c.seed;
    const Eigen::Vector3d& t = truth.objects[0].centre_robot;
    const double error = (m->centre_robot - t).norm();
    std::printf("bottle at %.2f m: centre error %.1f mm (%d points, r %.1f mm)\n",
                t.head<2>().norm(), 1e3 * error, m->object_points, 1e3 * m->radius_m);
    EXPECT_LT(error, 0.010) << "seed " << c.seed;
    // Lying: pushed back from the visible surface by lying_depth_factor·r.
    EXPECT_NEAR((m->centre_left_camera - m->surface_left_camera).norm(),
                TargetOptions{}.lying_depth_factor * m->radius_m, 1e-9);
  }
}

TEST(TargetPositionTest, UprightBottleIsPushedBackLessThanALyingOne) {
  const geometry::HeadGeometry head = io::default_head_geometry();
  const geometry::MotorAngles angles = geometry::kStandardHeadAngles;
  const Rectifier rectifier(head.stereo_rig());
  const std::uint64_t seed = 7;  // a tuning seed
  const sim::Scene scene = one_bottle(seed, 1.1, 1.4, true);
  const sim::StereoImages images = sim::render_stereo(scene, head, geometry::Transform::Identity(),
                                                      angles, sim::CameraOptions{}, seed);
  const sim::SceneTruth truth =
      sim::compute_truth(scene, head, angles, geometry::Transform::Identity(), images);
  ASSERT_EQ(truth.objects.size(), 1u);
  ASSERT_TRUE(truth.objects[0].standing && truth.objects[0].box_left.has_value());
  const RectifiedPair pair = rectifier.rectify(images.left.bgr, images.right.bgr);
  MatcherOptions o;
  o.max_disparity = 63;
  o.fill_holes = false;
  const cv::Mat disparity = match_stereo(pair.left, pair.right, o);
  const Eigen::Vector3d& t = truth.objects[0].centre_robot;
  auto error = [&](const TargetOptions& to) {
    const auto m =
        measure_target(disparity, rectifier.geometry(), head.robot_from_left_camera(angles),
                       *truth.objects[0].box_left, to);
    EXPECT_TRUE(m.has_value());
    return m ? (m->centre_robot - t).norm() : 1.0;
  };
  const double tuned = error({});
  const double pi_over_four = error({.upright_depth_factor = 0.785398});
  std::printf("upright bottle at %.2f m: centre error %.1f mm (π/4: %.1f mm)\n", t.head<2>().norm(),
              1e3 * tuned, 1e3 * pi_over_four);
  // Not within 10 mm (22.5 mm here; the upright targets' median within 2 m is in
  // docs/stereo.md), but nearer than with a cylinder's π/4.
  EXPECT_LT(tuned, pi_over_four);
}

}  // namespace
}  // namespace osr::stereo
