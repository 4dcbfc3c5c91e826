#pragma once
// The default litter detector (issue 11): cheap proposals (litter_proposals.hpp), each scored by
// the trained verifier (litter_verifier.hpp), then non-maximum suppression. Every detection
// carries its kind, its box (the proposal's, tight around the blob) and a confidence.

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "osr/vision/box_refiner.hpp"
#include "osr/vision/litter_proposals.hpp"
#include "osr/vision/litter_verifier.hpp"

namespace osr::vision {

struct CascadeOptions {
  ProposalOptions proposals;
  // The verifier's litter vote share to keep a detection; 0.6 had the best F1 on tuning seeds
  // 500–539 (0.5: P 0.743 R 0.722; 0.6: P 0.887 R 0.632).
  double min_confidence = 0.6;
  double nms_iou = 0.3;  // a detection overlapping a more confident one by more: dropped
  // A detection whose box, or a more confident one's, lies inside the other by this share of
  // the smaller box's area is a piece of the same object (a cap, a label, a bottle without its
  // shadow): dropped (1 = off; files written before it have 1).
  double nms_cover = 0.7;
  int max_detections = 50;
  // The frame is resized to this width (aspect kept) before proposals and verifier, and the
  // boxes scaled back, so that every pixel size above is relative to the image (0 = the frame
  // as it is: the street models, whose sizes are in pixels of the 640×480 head camera).
  int frame_width = 0;
  // A frame's detections below this share of its most confident one are dropped: in a photo
  // of one bottle its pieces and loose boxes score lower than the bottle (0 = off: street).
  double relative_confidence = 0;
  // A box the verifier gives at least this confidence is moved by the model's box refiner (when
  // it has one) and the moved box is scored too; NMS then keeps the better of the two.
  double refine_from = 0.2;
  std::string validate() const;
};

struct LitterDetection {
  cv::Rect2d box;
  LitterKind kind = LitterKind::kBottleLying;
  double confidence = 0;
};

// Everything the cascade needs, as `osr train --method cascade` writes it (io/cascade_model_file).
struct LitterCascadeModel {
  CascadeOptions options;
  LitterVerifier verifier;  // trained, with its VerifierOptions
  BoxRefiner refiner;       // untrained in files written before it: boxes are not moved
  std::string trained_on;   // for a person: which data made it
};

// One proposal and the verifier's verdict on it.
struct ScoredBox {
  cv::Rect box;
  Verdict verdict;
  // A refined box: the index of the box it was moved from (the same object: detection keeps
  // the more confident of the two); -1 for a proposal.
  int refined_from = -1;
};

// The verifier's verdict on each box of a CV_8UC3 BGR frame, in the boxes' order; then, with a
// trained refiner, each box at refine_from or more moved by it and scored (appended).
std::vector<ScoredBox> score_boxes(const cv::Mat& bgr, const std::vector<cv::Rect>& boxes,
                                   const LitterVerifier& verifier,
                                   const BoxRefiner* refiner = nullptr, double refine_from = 1);

// The boxes that survive NMS (IoU above nms_iou with a stronger survivor) and then the piece
// rule (nms_cover), strongest first: their indices, at most max_detections. Two boxes that
// `distinct` says are different objects (it gets the weaker's index, then the stronger's) never
// suppress each other.
std::vector<size_t> suppress_overlaps(
    const std::vector<cv::Rect2d>& boxes_strongest_first, const CascadeOptions& options,
    const std::function<bool(size_t, size_t)>& distinct = nullptr);

// The factor from a frame `frame_cols` wide to options.frame_width (1 when that is 0), and the
// frame brought to that width (the frame itself when the factor is 1).
double frame_scale(const CascadeOptions& options, int frame_cols);
cv::Mat at_frame_width(const cv::Mat& bgr, const CascadeOptions& options);

// The proposals of a CV_8UC3 BGR frame with the verifier's verdicts, in frame pixels (at
// options.frame_width when set, boxes scaled back).
std::vector<ScoredBox> score_proposals(const cv::Mat& bgr, const LitterVerifier& verifier,
                                       const CascadeOptions& options,
                                       const BoxRefiner* refiner = nullptr);
std::vector<ScoredBox> score_proposals(const cv::Mat& bgr, const LitterCascadeModel& model);

// The scored boxes at min_confidence or more, most confident first, after NMS; of a refined
// box and the box it was moved from only the more confident takes part.
std::vector<LitterDetection> select_detections(const std::vector<ScoredBox>& scored,
                                               const CascadeOptions& options);

// Detections in a CV_8UC3 BGR frame, most confident first. The verifier must be trained.
std::vector<LitterDetection> detect_litter(const cv::Mat& bgr, const LitterVerifier& verifier,
                                           const CascadeOptions& options,
                                           const BoxRefiner* refiner = nullptr);
// The same with the model's verifier, options and refiner.
std::vector<LitterDetection> detect_litter(const cv::Mat& bgr, const LitterCascadeModel& model);

}  // namespace osr::vision
