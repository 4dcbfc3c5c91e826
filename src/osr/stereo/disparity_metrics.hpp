#pragma once
// Scores of a disparity map against ground truth (Middlebury's): the share of evaluated pixels
// off by more than 1 px (bad1) and 2 px (bad2), holes (0 = unknown) counted as bad.

#include <opencv2/core.hpp>

namespace osr::stereo {

struct DisparityScore {
  double bad1 = 0, bad2 = 0;  // fractions of the evaluated pixels
  double coverage = 0;        // fraction of the evaluated pixels with a disparity
  int evaluated = 0;          // pixels with truth inside the mask
};

// `disparity` and `truth` CV_32FC1 in pixels (truth 0 = unknown, not evaluated); `mask` CV_8UC1
// (nonzero = evaluated) or empty for every pixel with truth. Throws osr::ContractViolation on
// mismatched sizes or types.
DisparityScore score_disparity(const cv::Mat& disparity, const cv::Mat& truth,
                               const cv::Mat& mask = {});

}  // namespace osr::stereo
