#include <gtest/gtest.h>

#include "osr/eval/detect_cascade.hpp"
#include "osr/eval/detect_scenes.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/io/head_config.hpp"
#include "osr/vision/lrf_fusion.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::eval {
namespace {

// A fixed street scene with its tilt scan: the bodies the scan measures, projected into the
// left image, confirm the detections of a verifier trained on that scene, and a confirmed
// detection's 3-D centre is the body's: within 30 mm of the truth.
TEST(LrfFusionTest, AFusedDetectionsCentreLiesWithin30MmOfTheTruth) {
  constexpr std::uint64_t kSeed = 4;  // overcast, litter within the LRF's reach
  const geometry::HeadGeometry geo = io::default_head_geometry();
  const StreetCapture c = capture_street_scene(kSeed, geo, true);
  ASSERT_TRUE(c.scan.has_value());
  const LabelledScene s = labelled_scene(kSeed, c);
  CascadeTrainingOptions t;
  t.scenes = 1;
  t.first_seed = kSeed;
  t.verifier.trees = 20;
  t.verifier.max_depth = 10;
  const vision::LitterCascadeModel model = train_cascade_on_scenes(t).model;
  const auto bodies = measured_bodies(*c.scan, geo, kSeed);
  ASSERT_FALSE(bodies.empty());
  const auto fused = vision::detect_litter_fused(c.bgr, model.verifier, model.options, bodies,
                                                 *c.scan, geo, c.truth.angles);
  int confirmed = 0;
  for (const auto& f : fused) {
    if (!f.centre_robot) continue;
    for (const LitterTruth& truth : s.litter)
      if (vision::intersection_over_union(f.detection.box, truth.box) >= 0.5) {
        ++confirmed;
        EXPECT_LT((*f.centre_robot - truth.centre_robot).norm(), 0.030)
            << "detection at " << f.detection.box << ", truth " << truth.box;
      }
  }
  EXPECT_GE(confirmed, 1);
}

TEST(LrfFusionTest, ABodysBoxContainsTheProjectionOfItsCentre) {
  const geometry::HeadGeometry geo = io::default_head_geometry();
  vision::LrfBody can;
  can.centre = Eigen::Vector3d(1.2, 0.1, 0.06);
  can.axis = Eigen::Vector3d::UnitZ();
  can.length = 0.12;
  can.radius = 0.033;
  const cv::Size image(640, 480);
  const auto box = vision::body_box_in_left_image(can, geo, geometry::kStandardHeadAngles, image);
  ASSERT_TRUE(box.has_value());
  const auto centre = geometry::locate_robot_point(geo, geometry::kStandardHeadAngles, can.centre);
  ASSERT_TRUE(centre.left.ok());
  EXPECT_TRUE(box->contains(cv::Point2d(centre.left.pixel.x(), centre.left.pixel.y())));
  // A can 1.2 m away spans some tens of pixels, not the frame.
  EXPECT_GT(box->height, 15);
  EXPECT_LT(box->height, 150);
  vision::LrfBody behind = can;
  behind.centre = Eigen::Vector3d(-1.0, 0, 0.06);
  EXPECT_FALSE(vision::body_box_in_left_image(behind, geo, geometry::kStandardHeadAngles, image));
}

}  // namespace
}  // namespace osr::eval
