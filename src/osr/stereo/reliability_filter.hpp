#pragma once
// Birchfield–Tomasi's post-processing (ALGORITHMS.md §8.4): the scanlines are matched
// independently, so disparities are spread between rows where they are reliable. Reliability
// is the length of the run of equal disparity a pixel belongs to; a reliable pixel spreads its
// disparity along the column (then along the row) until an intensity gradient across that
// direction, a reliable pixel of smaller disparity (the background keeps its edge), or — for a
// source of little reliability — a pixel one disparity nearer.

#include <opencv2/core.hpp>
#include <string>

namespace osr::stereo {

struct ReliabilityOptions {
  int highly_reliable = 12;      // p3: a smaller-disparity pixel this reliable stops spreading
  int moderately_reliable = 15;  // p4: a pixel this reliable spreads its disparity
  int slightly_reliable = 25;    // p5: below it, a source stops at a pixel one disparity nearer
  int gradient_threshold = 5;    // grey levels over 3 pixels: an intensity gradient
  std::string validate() const;
};

// Filters `disparity` (CV_16SC1, the scanline matcher's) in place with the left image
// `left` (CV_8UC1, same size): isolated errors, then propagation along columns, then rows.
// Throws osr::InvalidOptions on bad options, osr::ContractViolation on mismatched images.
void propagate_reliable_disparities(cv::Mat& disparity, const cv::Mat& left,
                                    const ReliabilityOptions& options);

}  // namespace osr::stereo
