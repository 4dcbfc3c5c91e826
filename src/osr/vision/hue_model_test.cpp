#include "osr/vision/hue_model.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace osr::vision {
namespace {

cv::Mat hsv_of(const cv::Mat& bgr) {
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  return hsv;
}

TEST(HueModelTest, HistogramPeaksAt255InTheTargetsHueBin) {
  // Pure blue (hue 120 in OpenCV's [0, 180)) falls in bin 120 / (180/16) = 10.
  const cv::Mat hsv = hsv_of(cv::Mat(20, 20, CV_8UC3, cv::Scalar(255, 0, 0)));
  const HueModel m = make_hue_model(hsv, {0, 0, 20, 20});
  EXPECT_FLOAT_EQ(m.histogram.at<float>(10), 255.f);
  EXPECT_FLOAT_EQ(cv::sum(m.histogram)[0], 255.f);
  EXPECT_DOUBLE_EQ(m.hue_fraction, 1.0);
}

TEST(HueModelTest, GreyAndDarkPixelsAreMaskedOut) {
  // Left half grey (S = 0), a dark red strip (V < 10), the rest saturated red.
  cv::Mat bgr(10, 20, CV_8UC3, cv::Scalar(128, 128, 128));
  bgr(cv::Rect(10, 0, 10, 10)).setTo(cv::Scalar(0, 0, 200));
  bgr(cv::Rect(10, 0, 10, 2)).setTo(cv::Scalar(0, 0, 5));
  const cv::Mat hsv = hsv_of(bgr);
  const HueModel m = make_hue_model(hsv, {0, 0, 20, 10});
  EXPECT_NEAR(m.hue_fraction, 80.0 / 200.0, 1e-12);
  cv::Mat p;
  back_project(hsv, m, p);
  EXPECT_EQ(p.at<uchar>(5, 2), 0);     // grey: no hue
  EXPECT_EQ(p.at<uchar>(0, 15), 0);    // too dark
  EXPECT_EQ(p.at<uchar>(5, 15), 255);  // the target's hue
}

TEST(HueModelTest, AllGreyRegionGivesAnEmptyHistogram) {
  const cv::Mat hsv = hsv_of(cv::Mat(10, 10, CV_8UC3, cv::Scalar(200, 200, 200)));
  const HueModel m = make_hue_model(hsv, {0, 0, 10, 10});
  EXPECT_EQ(m.hue_fraction, 0.0);
  EXPECT_EQ(cv::sum(m.histogram)[0], 0.0);
}

TEST(HueModelTest, BackProjectionWritesIntoARegionInPlace) {
  const cv::Mat hsv = hsv_of(cv::Mat(20, 20, CV_8UC3, cv::Scalar(0, 255, 0)));
  const HueModel m = make_hue_model(hsv, {0, 0, 20, 20});
  cv::Mat p = cv::Mat::zeros(20, 20, CV_8UC1);
  cv::Mat part = p(cv::Rect(5, 5, 4, 4));
  back_project(hsv(cv::Rect(5, 5, 4, 4)), m, part);
  EXPECT_EQ(cv::countNonZero(p), 16);
  EXPECT_EQ(p.at<uchar>(6, 6), 255);
}

}  // namespace
}  // namespace osr::vision
