// The stereo check on a rendered pair: the item's box gives its centre, a box on the bare
// street gives nothing, and bad options are refused.

#include "osr/pipeline/stereo_check.hpp"

#include <gtest/gtest.h>

#include "osr/core/error.hpp"
#include "osr/pipeline/pipeline_test_fakes.hpp"

namespace osr::pipeline {
namespace {

struct Pair {
  sim::SimulatedHead head;
  head::StereoFrame frame;
  Eigen::Vector3d truth;  // Σr
  cv::Rect2d box;         // the item's projection, padded

  explicit Pair(const sim::Scene& scene) : head(scene, testing::small_head()) {
    head.move_to({0.0, 0.436332, 0.0});
    frame = head.grab_stereo();
    truth = geometry::inverse(head.world_from_robot()) * head.scene().litter[0].centre_world();
    const auto p = geometry::locate_robot_point(head.geometry(), head.angles(), truth);
    box = cv::Rect2d(p.left.pixel.x() - 16, p.left.pixel.y() - 8, 32, 16);
  }
};

TEST(StereoCheck, TheItemsBoxGivesItsCentre) {
  Pair p(testing::one_item_scene(0, 1.4, 0.1, 0.4));
  const auto c = stereo_check(p.head.geometry())(p.frame, p.box);
  ASSERT_TRUE(c.has_value());
  EXPECT_LT((*c - p.truth).norm(), 0.03) << c->transpose() << " vs " << p.truth.transpose();
}

TEST(StereoCheck, ABoxOnTheBareStreetGivesNothing) {
  Pair p(testing::one_item_scene(0, 1.4, 0.1, 0.4));
  const cv::Rect2d bare = p.box + cv::Point2d(-70, 0);  // the street beside the item
  EXPECT_FALSE(stereo_check(p.head.geometry())(p.frame, bare).has_value());
}

TEST(StereoCheck, BadOptionsAreRefused) {
  StereoCheckOptions o;
  o.min_depth_m = 0;
  EXPECT_THROW(stereo_check(testing::small_head(), o), InvalidOptions);
  o = {};
  o.min_centre_height_m = -1;
  EXPECT_THROW(stereo_check(testing::small_head(), o), InvalidOptions);
}

}  // namespace
}  // namespace osr::pipeline
