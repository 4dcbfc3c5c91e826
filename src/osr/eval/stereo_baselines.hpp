#pragma once
// OpenCV's matchers as the stereo baselines, with the settings of OpenCV's own stereo_match
// sample: StereoBM (block 9, prefilter cap 31, texture 10, uniqueness 15, speckle 100/32,
// disp12MaxDiff 1) and StereoSGBM (block 5, P1 = 8·25, P2 = 32·25, uniqueness 10, speckle
// 100/32, disp12MaxDiff 1), in its full (MODE_SGBM, 5 paths) or 3-way (MODE_SGBM_3WAY) form.

#include <opencv2/core.hpp>

namespace osr::eval {

enum class OpenCvMatcher { kBm, kSgbm, kSgbm3Way };

// Disparities 0 … max_disparity (rounded up to OpenCV's multiple of 16) of a rectified CV_8UC1
// pair, as CV_32FC1 px with 0 = unknown (OpenCV's invalid pixels).
cv::Mat opencv_disparity(const cv::Mat& left, const cv::Mat& right, int max_disparity,
                         OpenCvMatcher matcher);

}  // namespace osr::eval
