#pragma once
// Detections drawn on the image they were found in: each box with its score, the target thick
// and red, the others thin and green.

#include <cstddef>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "osr/vision/subspace_detector.hpp"

namespace osr::draw {

// A BGR copy of the grayscale `gray` with the detections drawn.
cv::Mat draw_detections(const cv::Mat& gray, const std::vector<vision::Detection>& detections,
                        std::optional<std::size_t> target);

}  // namespace osr::draw
