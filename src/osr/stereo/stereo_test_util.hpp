#pragma once
// A synthetic rectified pair with known disparity: textured layers at several depths (a
// slanted background plane and fronto-parallel boxes), rendered into both views with their
// occlusions, so the truth and the occluded pixels are exact.

#include <opencv2/core.hpp>

namespace osr::stereo::testing {

struct LayeredPair {
  cv::Mat left, right;  // CV_8UC1
  cv::Mat truth;        // CV_32FC1, left view, px
  cv::Mat evaluate;     // CV_8UC1: 1 away from occlusions and disparity borders
};

LayeredPair layered_pair(int width, int height, unsigned seed);

}  // namespace osr::stereo::testing
