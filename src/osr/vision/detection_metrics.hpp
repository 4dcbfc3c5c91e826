#pragma once
// Precision and recall of detections against true boxes (IoU ≥ a threshold, one detection per
// true box, strongest detections matched first), for `osr eval detect`.

#include <opencv2/core.hpp>
#include <vector>

#include "osr/vision/subspace_detector.hpp"

namespace osr::vision {

struct MatchCounts {
  int true_positives = 0;   // detections matched to a true box
  int false_positives = 0;  // detections matched to none
  int false_negatives = 0;  // true boxes matched by none
  MatchCounts& operator+=(const MatchCounts& o);
  double precision() const;  // tp / (tp + fp); 1 when there are no detections
  double recall() const;     // tp / (tp + fn); 1 when there are no true boxes
};

MatchCounts match_detections(const std::vector<Detection>& detections,
                             const std::vector<cv::Rect2d>& truth, double min_iou = 0.5);

}  // namespace osr::vision
