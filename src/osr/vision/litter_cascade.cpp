#include "osr/vision/litter_cascade.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::vision {

std::string CascadeOptions::validate() const {
  if (std::string bad = proposals.validate(); !bad.empty()) return "proposals: " + bad;
  if (!(min_confidence >= 0 && min_confidence <= 1)) return "min_confidence must lie in [0, 1]";
  if (!(nms_iou > 0 && nms_iou <= 1)) return "nms_iou must lie in (0, 1]";
  if (!(nms_cover > 0 && nms_cover <= 1)) return "nms_cover must lie in (0, 1]";
  if (max_detections < 1) return "max_detections must be >= 1";
  if (frame_width != 0 && frame_width < 16) return "frame_width must be 0 or >= 16";
  if (!(relative_confidence >= 0 && relative_confidence <= 1))
    return "relative_confidence must lie in [0, 1]";
  if (!(refine_from >= 0 && refine_from <= 1)) return "refine_from must lie in [0, 1]";
  return {};
}

std::vector<ScoredBox> score_boxes(const cv::Mat& bgr, const std::vector<cv::Rect>& boxes,
                                   const LitterVerifier& verifier, const BoxRefiner* refiner,
                                   double refine_from) {
  OSR_CHECK(verifier.trained(), "score_boxes: the verifier must be trained");
  const bool refine = refiner && refiner->trained();
  OSR_CHECK(
      !refine || refiner->feature_length() == LitterVerifier::descriptor_length(verifier.options()),
      "score_boxes: the refiner must take the verifier's descriptor");
  const int descriptor = LitterVerifier::descriptor_length(verifier.options());
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  // Checked here, not in the parallel loop, so that a bad box is an error, not a lost thread.
  OSR_CHECK(bgr.type() == CV_8UC3, "score_boxes: a BGR 8-bit frame");
  for (const cv::Rect& box : boxes)
    OSR_CHECK((box & frame).area() > 0, "score_boxes: every box must overlap the frame");
  const int n = static_cast<int>(boxes.size());
  std::vector<ScoredBox> out(boxes.size());
  std::vector<cv::Rect> moved(boxes.size());  // empty: not moved
  // Boxes are independent: score them on all cores (the forest and HOG are read-only here).
  cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      const cv::Rect& box = boxes[static_cast<size_t>(i)];
      const cv::Mat row = LitterVerifier::features(bgr, box, verifier.options());
      out[static_cast<size_t>(i)] = {box, verifier.classify_features(row)};
      if (!refine || out[static_cast<size_t>(i)].verdict.confidence < refine_from) continue;
      const cv::Rect m = cv::Rect(refiner->refine(box, row.colRange(0, descriptor))) & frame;
      // A box hardly moved would only repeat its verdict.
      if (m.width >= 4 && m.height >= 4 && intersection_over_union(m, box) < 0.9)
        moved[static_cast<size_t>(i)] = m;
    }
  });
  std::vector<cv::Rect> to_score;
  std::vector<int> from;
  for (int i = 0; i < n; ++i)
    if (!moved[static_cast<size_t>(i)].empty()) {
      to_score.push_back(moved[static_cast<size_t>(i)]);
      from.push_back(i);
    }
  if (to_score.empty()) return out;
  std::vector<ScoredBox> second = score_boxes(bgr, to_score, verifier);
  for (size_t k = 0; k < second.size(); ++k) second[k].refined_from = from[k];
  out.insert(out.end(), second.begin(), second.end());
  return out;
}

std::vector<size_t> suppress_overlaps(const std::vector<cv::Rect2d>& boxes, const CascadeOptions& o,
                                      const std::function<bool(size_t, size_t)>& distinct) {
  require_valid(o, "suppress_overlaps");
  auto same = [&](size_t i, size_t k) { return !distinct || !distinct(i, k); };
  std::vector<size_t> kept;
  for (size_t i : greedy_suppression(boxes, o.nms_iou, o.max_detections, distinct)) {
    const cv::Rect2d& b = boxes[i];
    const bool piece = o.nms_cover < 1 && std::any_of(kept.begin(), kept.end(), [&](size_t k) {
                         return same(i, k) && (b & boxes[k]).area() >=
                                                  o.nms_cover * std::min(b.area(), boxes[k].area());
                       });
    if (!piece) kept.push_back(i);
  }
  return kept;
}

std::vector<LitterDetection> select_detections(const std::vector<ScoredBox>& in,
                                               const CascadeOptions& o) {
  require_valid(o, "select_detections");
  double top = 0;
  for (const ScoredBox& s : in) top = std::max(top, s.verdict.confidence);
  const double floor = std::max(o.min_confidence, o.relative_confidence * top);
  // A refined box and its source are one object: the less confident of the two steps aside
  // (ties keep the source), even where they overlap too little for NMS to tell.
  std::vector<bool> aside(in.size(), false);
  for (size_t i = 0; i < in.size(); ++i) {
    const int f = in[i].refined_from;
    if (f < 0 || static_cast<size_t>(f) >= in.size()) continue;
    if (in[i].verdict.confidence > in[static_cast<size_t>(f)].verdict.confidence)
      aside[static_cast<size_t>(f)] = true;
    else
      aside[i] = true;
  }
  std::vector<LitterDetection> scored;
  for (size_t i = 0; i < in.size(); ++i)
    if (!aside[i] && in[i].verdict.confidence >= floor)
      scored.push_back({in[i].box, in[i].verdict.kind, in[i].verdict.confidence});
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.confidence > b.confidence; });
  std::vector<cv::Rect2d> boxes;
  for (const LitterDetection& d : scored) boxes.push_back(d.box);
  std::vector<LitterDetection> kept;
  for (size_t i : suppress_overlaps(boxes, o)) kept.push_back(scored[i]);
  return kept;
}

double frame_scale(const CascadeOptions& o, int frame_cols) {
  return o.frame_width == 0 ? 1.0 : static_cast<double>(o.frame_width) / frame_cols;
}

cv::Mat at_frame_width(const cv::Mat& bgr, const CascadeOptions& o) {
  const double s = frame_scale(o, bgr.cols);
  if (s == 1.0) return bgr;
  cv::Mat work;
  cv::resize(bgr, work,
             cv::Size(o.frame_width, std::max(1, static_cast<int>(std::lround(bgr.rows * s)))), 0,
             0, s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  return work;
}

std::vector<ScoredBox> score_proposals(const cv::Mat& bgr, const LitterVerifier& verifier,
                                       const CascadeOptions& o, const BoxRefiner* refiner) {
  require_valid(o, "score_proposals");
  const double s = frame_scale(o, bgr.cols);
  if (s == 1.0)
    return score_boxes(bgr, litter_proposals(bgr, o.proposals), verifier, refiner, o.refine_from);
  OSR_CHECK(bgr.type() == CV_8UC3 && !bgr.empty(), "score_proposals: a BGR 8-bit frame");
  const cv::Mat work = at_frame_width(bgr, o);
  std::vector<ScoredBox> scored =
      score_boxes(work, litter_proposals(work, o.proposals), verifier, refiner, o.refine_from);
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  for (ScoredBox& b : scored) {
    const cv::Rect& r = b.box;
    b.box = cv::Rect(static_cast<int>(std::lround(r.x / s)), static_cast<int>(std::lround(r.y / s)),
                     static_cast<int>(std::lround(r.width / s)),
                     static_cast<int>(std::lround(r.height / s))) &
            frame;
  }
  return scored;
}

std::vector<ScoredBox> score_proposals(const cv::Mat& bgr, const LitterCascadeModel& model) {
  return score_proposals(bgr, model.verifier, model.options, &model.refiner);
}

std::vector<LitterDetection> detect_litter(const cv::Mat& bgr, const LitterVerifier& verifier,
                                           const CascadeOptions& o, const BoxRefiner* refiner) {
  require_valid(o, "detect_litter");
  return select_detections(score_proposals(bgr, verifier, o, refiner), o);
}

std::vector<LitterDetection> detect_litter(const cv::Mat& bgr, const LitterCascadeModel& model) {
  return detect_litter(bgr, model.verifier, model.options, &model.refiner);
}

}  // namespace osr::vision
