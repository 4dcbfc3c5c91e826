#include "osr/vision/template_cutting.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace osr::vision {
namespace {

TEST(TemplateCuttingTest, AlignsLongAxisAlongTheWidthAndAugments) {
  // A photo with a tall box whose top half is bright: after the 90° turn (clockwise) the bright
  // half is on the right.
  cv::Mat photo(200, 200, CV_8UC1, cv::Scalar(20));
  photo(cv::Rect(80, 20, 40, 60)).setTo(220);
  CutOptions o;
  o.rotations_deg = {};
  const auto t = cut_templates(photo, {cv::Rect(80, 20, 40, 120)}, o);
  ASSERT_EQ(t.size(), 4u);  // aligned, half-turn, mirror, mirror's half-turn
  for (const cv::Mat& m : t) {
    EXPECT_EQ(m.size(), cv::Size(150, 110));
    EXPECT_EQ(m.type(), CV_8UC1);
  }
  EXPECT_GT(t[0].at<unsigned char>(55, 140), 200);
  EXPECT_LT(t[0].at<unsigned char>(55, 10), 40);
  EXPECT_GT(t[1].at<unsigned char>(55, 10), 200);  // half-turn
  EXPECT_GT(t[2].at<unsigned char>(55, 10), 200);  // mirror
  o.rotations_deg = {-10, 10};
  EXPECT_EQ(cut_templates(photo, {cv::Rect(80, 20, 40, 120)}, o).size(), 12u);
}

TEST(TemplateCuttingTest, SkipsTinyAndClipsOutsideBoxes) {
  cv::Mat photo(100, 100, CV_8UC1, cv::Scalar(50));
  CutOptions o;
  o.rotations_deg = {};
  o.mirror = false;
  o.half_turn = false;
  EXPECT_TRUE(cut_templates(photo, {cv::Rect(10, 10, 5, 40)}, o).empty());
  EXPECT_EQ(cut_templates(photo, {cv::Rect(80, 80, 60, 60)}, o).size(), 1u);  // clipped to 20×20
  EXPECT_TRUE(cut_templates(photo, {cv::Rect(200, 200, 60, 60)}, o).empty());
}

}  // namespace
}  // namespace osr::vision
