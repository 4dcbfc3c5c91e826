#pragma once
// The colour model of CAMSHIFT (ALGORITHMS.md §4.6): a hue histogram of the target, built only
// from pixels bright and saturated enough to carry hue, and its back-projection P(x, y), the
// 8-bit probability of each pixel's hue. OpenCV's calcHist / calcBackProject do the counting;
// the masking, the scaling and the calculation region are ours.

#include <opencv2/core.hpp>
#include <string>

namespace osr::vision {

struct HueModelOptions {
  int bins = 16;            // hue bins over [0, 180) (the OpenCV camshift demo's 16)
  int min_saturation = 30;  // S below this carries no hue: masked (the demo's smin)
  int min_value = 10;       // V below this is too dark for hue: masked (the demo's vmin)
  int max_value = 255;      // V above this (saturated highlights) masked; 255: none
  std::string validate() const;
};

// A hue histogram: `bins` floats scaled so that the largest is 255 (§4.6 [IMPL]).
struct HueModel {
  cv::Mat histogram;        // CV_32F, bins × 1
  HueModelOptions options;  // the masking it was built with (applied again when projecting)
  double hue_fraction = 0;  // share of the region's pixels that carried hue (not masked)
  bool empty() const { return histogram.empty(); }
};

// CV_8UC1 mask of the pixels of a CV_8UC3 HSV image that carry hue under the options.
cv::Mat hue_mask(const cv::Mat& hsv, const HueModelOptions& options);

// The hue model of `region` of a CV_8UC3 HSV image (the region is clipped to the image; an empty
// clip is a ContractViolation). A region with no pixel carrying hue gives an all-zero histogram
// (hue_fraction 0): nothing to track. Throws InvalidOptions on invalid options.
HueModel make_hue_model(const cv::Mat& hsv, cv::Rect region, const HueModelOptions& options = {});

// P of a CV_8UC3 HSV image (or a region of one) into `probability`: CV_8UC1 of the same size,
// written in place when it already has that size and type (so it may be a region of a larger
// probability image), masked pixels 0.
void back_project(const cv::Mat& hsv, const HueModel& model, cv::Mat& probability);

}  // namespace osr::vision
