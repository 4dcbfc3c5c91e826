#include "osr/vision/detection_metrics.hpp"

#include <algorithm>
#include <numeric>

namespace osr::vision {

MatchCounts& MatchCounts::operator+=(const MatchCounts& o) {
  true_positives += o.true_positives;
  false_positives += o.false_positives;
  false_negatives += o.false_negatives;
  ignored += o.ignored;
  return *this;
}

double MatchCounts::precision() const {
  const int d = true_positives + false_positives;
  return d == 0 ? 1.0 : static_cast<double>(true_positives) / d;
}

double MatchCounts::recall() const {
  const int t = true_positives + false_negatives;
  return t == 0 ? 1.0 : static_cast<double>(true_positives) / t;
}

MatchCounts match_detections(const std::vector<Detection>& detections,
                             const std::vector<cv::Rect2d>& truth, double min_iou,
                             const std::vector<cv::Rect2d>& ignore) {
  std::vector<size_t> order(detections.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return detections[a].score > detections[b].score; });
  std::vector<bool> taken(truth.size(), false);
  MatchCounts c;
  for (size_t i : order) {
    double best = min_iou;
    int best_j = -1;
    for (size_t j = 0; j < truth.size(); ++j) {
      if (taken[j]) continue;
      const double iou = intersection_over_union(detections[i].box, truth[j]);
      if (iou >= best) {
        best = iou;
        best_j = static_cast<int>(j);
      }
    }
    if (best_j >= 0) {
      taken[best_j] = true;
      ++c.true_positives;
    } else if (std::any_of(ignore.begin(), ignore.end(), [&](const cv::Rect2d& g) {
                 return intersection_over_union(detections[i].box, g) >= min_iou;
               })) {
      ++c.ignored;
    } else {
      ++c.false_positives;
    }
  }
  c.false_negatives = static_cast<int>(std::count(taken.begin(), taken.end(), false));
  return c;
}

}  // namespace osr::vision
