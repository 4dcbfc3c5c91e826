// Every public entry point of `vision` that takes options: bad options are an
// osr::InvalidOptions naming the function, an image of the wrong type or size an
// osr::ContractViolation, never an OpenCV assertion or a crash (docs/errors.md).

#include <gtest/gtest.h>

#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "osr/core/error.hpp"
#include "osr/vision/eigen_model.hpp"
#include "osr/vision/subspace_detector.hpp"
#include "osr/vision/template_cutting.hpp"
#include "osr/vision/track_loop.hpp"
#include "vision_test_util.hpp"

namespace osr::vision {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(VisionBadOptionsTest, TrainingWithBadOptionsIsInvalidOptions) {
  const std::vector<cv::Mat> templates = synthetic::synthetic_template_set(2, 4);
  TrainingOptions o;
  o.width = 0;
  EXPECT_THROW(train_eigen_model(templates, o), InvalidOptions);
  o = {};
  o.k = -1;
  EXPECT_THROW(train_eigen_model(templates, o), InvalidOptions);
  o = {};
  o.cumulative = kNaN;
  EXPECT_THROW(train_eigen_model(templates, o), InvalidOptions);
}

TEST(VisionBadOptionsTest, DetectorWithBadOptionsOrModelIsInvalidOptions) {
  const testing::TrainedSet set = testing::trained_set(2, 4, 3);
  DetectorOptions o;
  o.threshold = kNaN;
  EXPECT_THROW(SubspaceDetector(set.model, {320, 240}, o), InvalidOptions);
  o = {};
  o.scales = {};
  EXPECT_THROW(SubspaceDetector(set.model, {320, 240}, o), InvalidOptions);
  EXPECT_THROW(detector_memory_bytes(set.model, {320, 240}, o), InvalidOptions);
  o = {};
  o.threads = 0;
  EXPECT_THROW(SubspaceDetector(set.model, {320, 240}, o), InvalidOptions);
  EigenModel broken = set.model;
  broken.basis.pop_back();
  EXPECT_THROW(SubspaceDetector(broken, {320, 240}), InvalidOptions);
  EXPECT_THROW(SubspaceDetector(set.model, {0, 240}), ContractViolation);
}

TEST(VisionBadOptionsTest, DetectingInAFrameOfTheWrongSizeOrTypeIsAContractViolation) {
  const testing::TrainedSet set = testing::trained_set(2, 4, 3);
  DetectorOptions o;
  o.scales = {1.0};
  o.threads = 1;
  SubspaceDetector detector(set.model, {320, 240}, o);
  EXPECT_THROW(detector.detect(cv::Mat(200, 320, CV_8UC1, cv::Scalar(0))), ContractViolation);
  EXPECT_THROW(detector.detect(cv::Mat(240, 320, CV_32FC1, cv::Scalar(0))), ContractViolation);
  EXPECT_NO_THROW(detector.detect(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0))));
}

TEST(VisionBadOptionsTest, ScoringAWindowOutsideTheImageIsAContractViolation) {
  const testing::TrainedSet set = testing::trained_set(2, 4, 3);
  const cv::Mat gray(240, 320, CV_8UC1, cv::Scalar(50));
  EXPECT_THROW(direct_score(set.model, gray, 300, 0), ContractViolation);
  EXPECT_THROW(nearest_template(set.model, gray, -1, 0), ContractViolation);
  EXPECT_THROW(reconstruct(set.model, cv::Mat(3, 3, CV_64F, cv::Scalar(0))), ContractViolation);
}

TEST(VisionBadOptionsTest, CuttingTemplatesWithBadOptionsIsInvalidOptions) {
  const cv::Mat gray(240, 320, CV_8UC1, cv::Scalar(50));
  const std::vector<cv::Rect> boxes = {{10, 10, 60, 40}};
  CutOptions o;
  o.width = 1;
  EXPECT_THROW(cut_templates(gray, boxes, o), InvalidOptions);
  o = {};
  o.rotations_deg = {kNaN};
  EXPECT_THROW(cut_templates(gray, boxes, o), InvalidOptions);
  EXPECT_THROW(cut_templates(cv::Mat(240, 320, CV_8UC3), boxes), ContractViolation);
}

TEST(VisionBadOptionsTest, TrackingWithBadOptionsIsInvalidOptions) {
  CamShiftOptions c;
  c.hue.bins = 0;
  EXPECT_THROW(CamShiftTracker{c}, InvalidOptions);
  c = {};
  c.loss.min_mass_fraction = kNaN;
  EXPECT_THROW(CamShiftTracker{c}, InvalidOptions);
  c = {};
  c.scale_smoothing = 0;
  EXPECT_THROW(CamShiftTracker{c}, InvalidOptions);
  HueModelOptions h;
  h.max_value = 5;  // below min_value
  const cv::Mat hsv(20, 20, CV_8UC3, cv::Scalar(0, 255, 255));
  EXPECT_THROW(make_hue_model(hsv, {0, 0, 10, 10}, h), InvalidOptions);
  TrackLoopOptions l;
  l.confirm_frames = 0;
  EXPECT_THROW(TrackLoop(nullptr, l), InvalidOptions);
  l = {};
  l.identities.gate = kNaN;
  EXPECT_THROW(TrackLoop(nullptr, l), InvalidOptions);
  IdentityOptions i;
  i.forget_after_frames = 0;
  EXPECT_THROW(ObjectIdentities{i}, InvalidOptions);
}

TEST(VisionBadOptionsTest, TrackingTheWrongImageIsAContractViolation) {
  CamShiftTracker tracker;
  const cv::Mat bgr(240, 320, CV_8UC3, cv::Scalar(0, 0, 255));
  EXPECT_THROW(tracker.init(cv::Mat(240, 320, CV_8UC1), {10, 10, 20, 20}), ContractViolation);
  EXPECT_THROW(tracker.init(bgr, {400, 10, 20, 20}), ContractViolation);  // outside the frame
  tracker.init(bgr, {10, 10, 20, 20});
  EXPECT_THROW(tracker.update(cv::Mat(100, 100, CV_8UC3)), ContractViolation);
  EXPECT_THROW(make_hue_model(cv::Mat(20, 20, CV_8UC1), {0, 0, 5, 5}), ContractViolation);
}

}  // namespace
}  // namespace osr::vision
