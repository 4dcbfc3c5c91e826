#pragma once
// The Birchfield–Tomasi stereo matcher (ALGORITHMS.md §8): the sampling-insensitive cost, the
// scanline dynamic programme, the reliability post-processing, a left–right consistency check
// that marks pixels the two views disagree on as unknown, and sub-pixel refinement. Rows are
// split between `threads` threads. Input: a rectified pair (x_right = x_left − d).

#include <opencv2/core.hpp>
#include <string>

#include "osr/stereo/reliability_filter.hpp"
#include "osr/stereo/scanline_dp.hpp"
#include "osr/stereo/subpixel.hpp"

namespace osr::stereo {

struct MatcherOptions {
  int max_disparity = 63;  // D: disparities 0 … D (must be < the image width)
  int cost_radius = 1;     // BT cost summed over (2r+1)² pixels; 0: the paper's pixel-to-pixel
  ScanlineOptions scanline;
  bool postprocess = true;  // §8.4 propagation between rows
  ReliabilityOptions reliability;
  bool left_right_check = true;  // match the right view too; disagreeing pixels → unknown
  int left_right_tolerance = 1;  // px
  bool fill_holes = true;  // the check's holes → the smaller neighbouring disparity in the row
  bool subpixel = true;
  SubpixelOptions subpixel_options;
  int threads = 2;
  std::string validate() const;
};

// Disparities of the left image, CV_32FC1 in pixels, 0 = unknown. Images CV_8UC1 or CV_8UC3
// (BGR, converted to grey) of one size. Throws osr::InvalidOptions on bad options,
// osr::ContractViolation when the images differ in size or type or D ≥ their width.
cv::Mat match_stereo(const cv::Mat& left, const cv::Mat& right, const MatcherOptions& options);

// The whole-pixel disparities of one view (CV_16SC1) before the left–right check: cost,
// scanlines, post-processing. Grey images; exposed for tests and the benchmark.
cv::Mat match_view(const cv::Mat& left_gray, const cv::Mat& right_gray,
                   const MatcherOptions& options);

}  // namespace osr::stereo
