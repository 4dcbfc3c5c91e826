#pragma once
// A street frame as the litter cascade saw it, for a person checking the evaluation: the truth
// boxes (to find: green; don't care: grey), the proposals (thin blue), and the detections
// (yellow where they hit a truth box at IoU >= 0.5, red where they are false), each with its
// kind and confidence.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "osr/vision/litter_cascade.hpp"

namespace osr::draw {

struct TruthBox {
  cv::Rect2d box;
  std::string label;  // e.g. "can 1.4m"
  bool to_find = true;
};

cv::Mat draw_litter_scene(const cv::Mat& bgr, const std::vector<TruthBox>& truth,
                          const std::vector<vision::ScoredBox>& proposals,
                          const std::vector<vision::LitterDetection>& detections);

}  // namespace osr::draw
