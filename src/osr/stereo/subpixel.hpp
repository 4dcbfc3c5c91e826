#pragma once
// Sub-pixel refinement of whole-pixel disparities: a few Gauss–Newton (Lucas–Kanade) steps of
// the 1-D shift that best aligns a small window of the left image with the right image around
// each pixel's match. Unlike a parabola through three costs it has no pull toward whole
// pixels, which matters for depth: at 2 m one pixel of disparity is 6 cm here.

#include <opencv2/core.hpp>
#include <string>

namespace osr::stereo {

struct SubpixelOptions {
  int radius = 2;      // window (2r+1)² of the least-squares fit
  int iterations = 2;  // Gauss–Newton steps
  // Only pixels whose window's whole-pixel disparities span at most this many pixels are
  // refined (a slanted surface spans 1; a depth edge more, and there one shift fits neither).
  int max_window_range = 1;
  std::string validate() const;
};

// `disparity` CV_16SC1 whole pixels (0 = unknown, left alone), `left`/`right` CV_8UC1 of the
// same size. Returns CV_32FC1 disparities, each moved by at most half a pixel (the scanline
// matcher chose the whole pixel; a fit that wants more is not trusted beyond it).
// Rows are split between `threads` threads.
cv::Mat refine_subpixel(const cv::Mat& disparity, const cv::Mat& left, const cv::Mat& right,
                        const SubpixelOptions& options, int threads = 1);

}  // namespace osr::stereo
