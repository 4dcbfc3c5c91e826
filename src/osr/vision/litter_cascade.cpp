#include "osr/vision/litter_cascade.hpp"

#include <algorithm>

#include "osr/core/error.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::vision {

std::string CascadeOptions::validate() const {
  if (std::string bad = proposals.validate(); !bad.empty()) return "proposals: " + bad;
  if (!(min_confidence >= 0 && min_confidence <= 1)) return "min_confidence must lie in [0, 1]";
  if (!(nms_iou > 0 && nms_iou <= 1)) return "nms_iou must lie in (0, 1]";
  if (max_detections < 1) return "max_detections must be >= 1";
  return {};
}

std::vector<LitterDetection> detect_litter(const cv::Mat& bgr, const LitterVerifier& verifier,
                                           const CascadeOptions& o) {
  require_valid(o, "detect_litter");
  OSR_CHECK(verifier.trained(), "detect_litter: the verifier must be trained");
  std::vector<LitterDetection> scored;
  for (const cv::Rect& box : litter_proposals(bgr, o.proposals)) {
    const Verdict v = verifier.classify(bgr, box);
    if (v.confidence >= o.min_confidence) scored.push_back({box, v.kind, v.confidence});
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.confidence > b.confidence; });
  std::vector<cv::Rect2d> boxes;
  for (const LitterDetection& d : scored) boxes.push_back(d.box);
  std::vector<LitterDetection> kept;
  for (size_t i : greedy_suppression(boxes, o.nms_iou, o.max_detections)) kept.push_back(scored[i]);
  return kept;
}

}  // namespace osr::vision
