#include "osr/vision/track_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "osr/core/error.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::vision {

const char* to_string(LoopState s) {
  switch (s) {
    case LoopState::kSearch:
      return "search";
    case LoopState::kConfirm:
      return "confirm";
    case LoopState::kTrack:
      return "track";
    case LoopState::kLost:
      return "lost";
  }
  return "search";
}

std::string TrackLoopOptions::validate() const {
  if (confirm_frames < 1) return "confirm_frames must be >= 1";
  if (!(confirm_iou >= 0 && confirm_iou <= 1)) return "confirm_iou must lie in [0, 1]";
  if (detect_every < 1) return "detect_every must be >= 1";
  if (!(agree_iou >= 0 && agree_iou <= 1)) return "agree_iou must lie in [0, 1]";
  if (max_disagreements < 1) return "max_disagreements must be >= 1";
  if (max_misses < 0) return "max_misses must be >= 0";
  if (lost_patience_frames < 0) return "lost_patience_frames must be >= 0";
  if (!(detect_margin >= 0)) return "detect_margin must be >= 0";
  if (const std::string e = tracker.validate(); !e.empty()) return "tracker: " + e;
  if (const std::string e = identities.validate(); !e.empty()) return "identities: " + e;
  return {};
}

namespace {}  // namespace

cv::Rect detection_region(const cv::Rect2d& box, cv::Size frame, double margin) {
  const double need_w = box.width * (1 + 2 * margin), need_h = box.height * (1 + 2 * margin);
  cv::Size size = frame;
  for (const int d : {4, 2}) {
    const cv::Size s(frame.width / d, frame.height / d);
    if (s.width >= need_w && s.height >= need_h) {
      size = s;
      break;
    }
  }
  const int x = static_cast<int>(std::lround(box.x + box.width / 2 - size.width / 2.0));
  const int y = static_cast<int>(std::lround(box.y + box.height / 2 - size.height / 2.0));
  return {std::clamp(x, 0, frame.width - size.width), std::clamp(y, 0, frame.height - size.height),
          size.width, size.height};
}

TrackLoop::TrackLoop(BoxDetector detector, const TrackLoopOptions& options)
    : detector_(std::move(detector)),
      options_((require_valid(options, "TrackLoop"), options)),
      tracker_(options_.tracker),
      identities_(options_.identities) {}

LoopFrame TrackLoop::start(const cv::Mat& bgr, const cv::Rect2d& box) {
  ++frame_;
  LoopFrame f;
  f.index = frame_;
  return begin_tracking(bgr, box, identities_.add(box, frame_), f);
}

LoopFrame TrackLoop::step(const cv::Mat& bgr) {
  ++frame_;
  LoopFrame f;
  f.index = frame_;
  switch (state_) {
    case LoopState::kTrack:
      return track(bgr, f);
    case LoopState::kConfirm:
      return confirm(bgr, f);
    case LoopState::kSearch:
    case LoopState::kLost:
      return search(bgr, f);
  }
  return f;
}

LoopFrame TrackLoop::begin_tracking(const cv::Mat& bgr, const cv::Rect2d& box, int id,
                                    LoopFrame f) {
  // The lost target found again keeps its hue model; a new target brings its own.
  const TrackStep s =
      id == lost_id_ && tracker_.has_model() ? tracker_.resume(bgr, box) : tracker_.init(bgr, box);
  if (s.lost()) {
    state_ = lost_id_ >= 0 ? LoopState::kLost : LoopState::kSearch;
    f.state = state_;
    f.loss = s.loss;
    return f;
  }
  state_ = LoopState::kTrack;
  target_id_ = id;
  lost_id_ = -1;
  since_detection_ = 0;
  disagreements_ = 0;
  misses_ = 0;
  identities_.update(id, s.box, frame_);
  f.state = state_;
  f.id = id;
  f.box = s.box;
  return f;
}

LoopFrame TrackLoop::track(const cv::Mat& bgr, LoopFrame f) {
  const TrackStep s = tracker_.update(bgr);
  LossReason loss = s.loss;
  cv::Rect2d box = s.box;
  if (!s.lost() && detector_ && ++since_detection_ >= options_.detect_every) {
    since_detection_ = 0;
    f.detector_ran = true;
    const cv::Rect region = options_.detect_near_track
                                ? detection_region(box, bgr.size(), options_.detect_margin)
                                : cv::Rect({0, 0}, bgr.size());
    std::vector<cv::Rect2d> found = detector_(bgr(region));
    for (cv::Rect2d& d : found) d += cv::Point2d(region.tl());
    // The detection that best overlaps the track confirms it; the rest keep their own ids.
    int best = -1;
    double best_iou = options_.agree_iou;
    for (size_t k = 0; k < found.size(); ++k)
      if (const double v = intersection_over_union(found[k], box); v >= best_iou) {
        best_iou = v;
        best = static_cast<int>(k);
      }
    std::vector<cv::Rect2d> others;
    for (size_t k = 0; k < found.size(); ++k)
      if (static_cast<int>(k) != best) others.push_back(found[k]);
    const double gate = options_.identities.gate * std::max(box.width, box.height);
    bool near = false;
    for (const cv::Rect2d& d : found)
      near |= cv::norm((d.tl() + d.br()) * 0.5 - (box.tl() + box.br()) * 0.5) <= gate;
    if (best >= 0) {
      disagreements_ = misses_ = 0;
      box = found[static_cast<size_t>(best)];
      tracker_.recentre(box);
    } else if (near) {
      misses_ = 0;
      if (++disagreements_ >= options_.max_disagreements) loss = LossReason::kDetectorDisagrees;
    } else {
      disagreements_ = 0;
      if (++misses_ >= options_.max_misses && options_.max_misses > 0)
        loss = LossReason::kDetectorDisagrees;
    }
    identities_.update(target_id_, box, frame_);
    identities_.associate(others, frame_, target_id_);
  }
  if (loss != LossReason::kNone) {
    state_ = LoopState::kLost;
    lost_id_ = target_id_;
    lost_frame_ = frame_;
    target_id_ = -1;
    f.state = state_;
    f.loss = loss;
    return f;
  }
  identities_.update(target_id_, box, frame_);
  f.state = state_;
  f.id = target_id_;
  f.box = box;
  return f;
}

LoopFrame TrackLoop::choose(const std::vector<cv::Rect2d>& boxes, const std::vector<int>& ids,
                            cv::Size image, LoopFrame f) {
  int pick = -1;
  for (size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == lost_id_) pick = static_cast<int>(k);
  // Right after a loss only the lost target may come back: an occluder passing should not
  // hand the robot another bottle.
  const bool waiting = lost_id_ >= 0 && frame_ - lost_frame_ <= options_.lost_patience_frames;
  if (pick < 0 && !waiting) {
    // §4.1: the candidate nearest the centre of the lower image edge, (W/2, H − 1).
    const cv::Point2d lower(image.width / 2.0, image.height - 1.0);
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < boxes.size(); ++k) {
      const cv::Point2d c(boxes[k].x + boxes[k].width / 2, boxes[k].y + boxes[k].height / 2);
      if (const double d = cv::norm(c - lower); d < best) {
        best = d;
        pick = static_cast<int>(k);
      }
    }
  }
  if (pick < 0) {
    state_ = lost_id_ >= 0 ? LoopState::kLost : LoopState::kSearch;
    f.state = state_;
    return f;
  }
  target_id_ = ids[static_cast<size_t>(pick)];
  candidate_ = boxes[static_cast<size_t>(pick)];
  confirmations_ = 1;
  state_ = LoopState::kConfirm;
  f.state = state_;
  f.id = target_id_;
  f.box = candidate_;
  return f;
}

void TrackLoop::candidates(const cv::Mat& bgr, std::vector<cv::Rect2d>& boxes,
                           std::vector<int>& ids, LoopFrame& f) {
  boxes.clear();
  ids.clear();
  // The lost target first, by its own colour where it is expected: a mean-shift search costs
  // a fraction of a millisecond, the detector tens of them.
  if (const KnownObject* lost = lost_id_ >= 0 ? identities_.find(lost_id_) : nullptr;
      lost && options_.colour_reacquire) {
    if (const auto again = tracker_.find_again(bgr, identities_.predicted_box(*lost, frame_))) {
      boxes.push_back(*again);
      ids.push_back(lost_id_);
      identities_.update(lost_id_, *again, frame_);
      return;
    }
  }
  if (detector_) {
    f.detector_ran = true;
    boxes = detector_(bgr);
    ids = identities_.associate(boxes, frame_);
  }
}

LoopFrame TrackLoop::search(const cv::Mat& bgr, LoopFrame f) {
  f.state = state_;
  std::vector<cv::Rect2d> found;
  std::vector<int> ids;
  candidates(bgr, found, ids, f);
  f = choose(found, ids, bgr.size(), f);
  if (state_ == LoopState::kConfirm && confirmations_ >= options_.confirm_frames)
    return begin_tracking(bgr, candidate_, target_id_, f);
  return f;
}

LoopFrame TrackLoop::confirm(const cv::Mat& bgr, LoopFrame f) {
  std::vector<cv::Rect2d> found;
  std::vector<int> ids;
  candidates(bgr, found, ids, f);
  for (size_t k = 0; k < found.size(); ++k) {
    if (ids[k] != target_id_ ||
        intersection_over_union(found[k], candidate_) < options_.confirm_iou)
      continue;
    candidate_ = found[k];
    if (++confirmations_ >= options_.confirm_frames)
      return begin_tracking(bgr, candidate_, target_id_, f);
    f.state = state_;
    f.id = target_id_;
    f.box = candidate_;
    return f;
  }
  // Not seen at a consistent place: start over from this frame's detections.
  state_ = lost_id_ >= 0 ? LoopState::kLost : LoopState::kSearch;
  target_id_ = -1;
  return choose(found, ids, bgr.size(), f);
}

}  // namespace osr::vision
