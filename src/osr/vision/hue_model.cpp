#include "osr/vision/hue_model.hpp"

#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"

namespace osr::vision {

std::string HueModelOptions::validate() const {
  if (bins < 1 || bins > 180) return "bins must lie in [1, 180]";
  if (min_saturation < 0 || min_saturation > 255) return "min_saturation must lie in [0, 255]";
  if (min_value < 0 || min_value > 255) return "min_value must lie in [0, 255]";
  if (max_value < min_value || max_value > 255) return "max_value must lie in [min_value, 255]";
  return {};
}

cv::Mat hue_mask(const cv::Mat& hsv, const HueModelOptions& o) {
  OSR_CHECK(hsv.type() == CV_8UC3, "hue_mask: the image must be CV_8UC3 HSV");
  cv::Mat mask;
  cv::inRange(hsv, cv::Scalar(0, o.min_saturation, o.min_value), cv::Scalar(180, 255, o.max_value),
              mask);
  return mask;
}

namespace {

constexpr float kHueRange[] = {0.f, 180.f};

cv::Rect clip(cv::Rect region, const cv::Mat& image) {
  return region & cv::Rect(0, 0, image.cols, image.rows);
}

}  // namespace

HueModel make_hue_model(const cv::Mat& hsv, cv::Rect region, const HueModelOptions& o) {
  require_valid(o, "make_hue_model");
  OSR_CHECK(hsv.type() == CV_8UC3, "make_hue_model: the image must be CV_8UC3 HSV");
  const cv::Rect r = clip(region, hsv);
  OSR_CHECK(r.area() > 0, "make_hue_model: the region lies outside the image");
  const cv::Mat roi = hsv(r);
  const cv::Mat mask = hue_mask(roi, o);
  HueModel m;
  m.options = o;
  m.hue_fraction = static_cast<double>(cv::countNonZero(mask)) / r.area();
  const int channels[] = {0};
  const int sizes[] = {o.bins};
  const float* ranges[] = {kHueRange};
  cv::calcHist(&roi, 1, channels, mask, m.histogram, 1, sizes, ranges);
  double peak = 0;
  cv::minMaxLoc(m.histogram, nullptr, &peak);
  m.histogram *= peak > 0 ? 255.0 / peak : 0.0;
  return m;
}

void back_project(const cv::Mat& hsv, const HueModel& model, cv::Mat& probability) {
  OSR_CHECK(hsv.type() == CV_8UC3, "back_project: the image must be CV_8UC3 HSV");
  OSR_CHECK(!model.empty(), "back_project: empty hue model");
  if (hsv.empty()) return;
  const int channels[] = {0};
  const float* ranges[] = {kHueRange};
  cv::calcBackProject(&hsv, 1, channels, model.histogram, probability, ranges);
  // Pixels whose hue is noise (too dark, too grey) say nothing about the target.
  const cv::Mat no_hue = ~hue_mask(hsv, model.options);
  probability.setTo(0, no_hue);
}

}  // namespace osr::vision
