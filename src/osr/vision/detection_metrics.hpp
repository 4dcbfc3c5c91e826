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
  int ignored = 0;          // detections on "don't care" boxes (neither true nor false)
  MatchCounts& operator+=(const MatchCounts& o);
  double precision() const;  // tp / (tp + fp); 1 when there are no detections
  double recall() const;     // tp / (tp + fn); 1 when there are no true boxes
};

// `ignore`: "don't care" boxes (objects that need not be found: a can, a standing bottle, a
// bottle cut by the image edge). A detection matching no true box but one of these at
// IoU ≥ min_iou counts neither as a true nor as a false positive.
MatchCounts match_detections(const std::vector<Detection>& detections,
                             const std::vector<cv::Rect2d>& truth, double min_iou = 0.5,
                             const std::vector<cv::Rect2d>& ignore = {});

}  // namespace osr::vision
