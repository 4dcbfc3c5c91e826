// Every public entry point of `stereo` that takes options: bad options are an
// osr::InvalidOptions naming the function, mismatched images an osr::ContractViolation, never
// an OpenCV assertion or a crash (docs/errors.md).

#include <gtest/gtest.h>

#include <limits>
#include <opencv2/core.hpp>

#include "osr/core/error.hpp"
#include "osr/core/error_test_util.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/stereo/bt_cost.hpp"
#include "osr/stereo/bt_matcher.hpp"
#include "osr/stereo/depth.hpp"
#include "osr/stereo/disparity_metrics.hpp"
#include "osr/stereo/rectification.hpp"
#include "osr/stereo/target_position.hpp"

namespace osr::stereo {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(StereoBadOptionsTest, MatcherWithBadOptionsIsInvalidOptions) {
  const cv::Mat img(40, 60, CV_8UC1, cv::Scalar(100));
  MatcherOptions o;
  o.max_disparity = 0;
  EXPECT_NE(invalid_options_message([&] { match_stereo(img, img, o); }).find("match_stereo"),
            std::string::npos);
  o = {};
  o.scanline.occlusion_penalty = kNaN;
  EXPECT_THROW(match_stereo(img, img, o), InvalidOptions);
  o = {};
  o.reliability.moderately_reliable = 0;
  EXPECT_THROW(match_stereo(img, img, o), InvalidOptions);
  o = {};
  o.subpixel_options.iterations = 0;
  EXPECT_THROW(match_stereo(img, img, o), InvalidOptions);
  o = {};
  o.threads = 0;
  EXPECT_THROW(match_view(img, img, o), InvalidOptions);
  EXPECT_THROW(bt_cost_volume(img, img, {.max_disparity = 300}), InvalidOptions);
  EXPECT_THROW(refine_subpixel(cv::Mat(40, 60, CV_16SC1), img, img, {.radius = -1}),
               InvalidOptions);
  cv::Mat disparity(40, 60, CV_16SC1, cv::Scalar(0));
  EXPECT_THROW(propagate_reliable_disparities(disparity, img, {.highly_reliable = 0}),
               InvalidOptions);
}

TEST(StereoBadOptionsTest, MismatchedImagesAreContractViolations) {
  const cv::Mat a(40, 60, CV_8UC1, cv::Scalar(0)), b(40, 61, CV_8UC1, cv::Scalar(0));
  MatcherOptions o;
  o.max_disparity = 16;
  EXPECT_THROW(match_stereo(a, b, o), ContractViolation);
  o.max_disparity = 60;  // not less than the width
  EXPECT_THROW(match_stereo(a, a, o), ContractViolation);
  EXPECT_THROW(match_stereo(cv::Mat(40, 60, CV_32FC1), cv::Mat(40, 60, CV_32FC1), {}),
               ContractViolation);
  EXPECT_THROW(score_disparity(cv::Mat(4, 4, CV_32FC1), cv::Mat(4, 5, CV_32FC1)),
               ContractViolation);
}

TEST(StereoBadOptionsTest, GeometryMismatchesAreContractViolations) {
  const geometry::HeadGeometry head;
  const Rectifier rectifier(head.stereo_rig());
  const cv::Mat small(10, 10, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(rectifier.rectify(small, small), ContractViolation);
  EXPECT_THROW(disparity_to_points(cv::Mat(10, 10, CV_32FC1), rectifier.geometry()),
               ContractViolation);
  // The cameras swapped: the "right" camera sits to the left.
  geometry::HeadGeometry swapped = head;
  std::swap(swapped.lrf_from_left_camera, swapped.lrf_from_right_camera);
  EXPECT_THROW(Rectifier{swapped.stereo_rig()}, ContractViolation);
  TargetOptions t;
  t.min_points = 0;
  const cv::Mat d(head.left_intrinsics.height, head.left_intrinsics.width, CV_32FC1, cv::Scalar(0));
  EXPECT_THROW(
      measure_target(d, rectifier.geometry(), geometry::Transform::Identity(), {0, 0, 10, 10}, t),
      InvalidOptions);
  t = {};
  t.lying_depth_factor = 1.5;
  EXPECT_THROW(
      measure_target(d, rectifier.geometry(), geometry::Transform::Identity(), {0, 0, 10, 10}, t),
      InvalidOptions);
  EXPECT_FALSE(
      measure_target(d, rectifier.geometry(), geometry::Transform::Identity(), {0, 0, 10, 10})
          .has_value());
}

}  // namespace
}  // namespace osr::stereo
