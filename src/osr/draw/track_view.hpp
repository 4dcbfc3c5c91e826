#pragma once
// One frame of the track loop drawn for a person: the box in the state's colour (track green,
// confirm yellow), the identity, the state and the frame index.

#include <opencv2/core.hpp>

#include "osr/vision/track_loop.hpp"

namespace osr::draw {

// A copy of the CV_8UC3 BGR frame with the loop's frame drawn on it.
cv::Mat draw_track_frame(const cv::Mat& bgr, const vision::LoopFrame& frame);

}  // namespace osr::draw
