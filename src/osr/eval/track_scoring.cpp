#include "osr/eval/track_scoring.hpp"

#include <algorithm>
#include <cmath>

#include "osr/vision/subspace_detector.hpp"

namespace osr::eval {

namespace {

double median_or_zero(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

TrackScorer::TrackScorer(std::string tracker, std::string protocol, double min_iou)
    : min_iou_(min_iou) {
  f_.tracker = std::move(tracker);
  f_.protocol = std::move(protocol);
}

void TrackScorer::begin_sequence() {
  if (lost_at_ >= 0) ++f_.never_reacquired;
  lost_at_ = -1;
  frame_ = 0;
  last_id_ = -1;
  ++f_.sequences;
}

void TrackScorer::add(const ScoredFrame& s) {
  ++f_.frames;
  total_ms_ += s.ms;
  const bool hit =
      s.truth && s.box && vision::intersection_over_union(*s.truth, *s.box) >= min_iou_;
  if (s.visible) {
    ++f_.visible_frames;
    success_ += hit;
    if (s.box && s.truth)
      centre_errors_.push_back(cv::norm(vision::box_centre(*s.box) - vision::box_centre(*s.truth)));
  }
  if (s.lost) {
    ++f_.losses;
    if (lost_at_ >= 0) ++f_.never_reacquired;  // lost again before it was recovered
    lost_at_ = frame_;
  } else if (hit && lost_at_ >= 0) {
    reacquire_.push_back(frame_ - lost_at_);
    lost_at_ = -1;
  }
  if (hit && s.id >= 0) {
    if (last_id_ >= 0 && s.id != last_id_) ++f_.identity_switches;
    last_id_ = s.id;
  }
  ++frame_;
}

TrackFigures TrackScorer::figures() const {
  TrackFigures f = f_;
  if (lost_at_ >= 0) ++f.never_reacquired;
  f.success_rate = f.visible_frames ? static_cast<double>(success_) / f.visible_frames : 0.0;
  f.center_error_px = median_or_zero(centre_errors_);
  if (!reacquire_.empty()) f.reacquire_frames = median_or_zero(reacquire_);
  f.ms_per_frame = f.frames ? total_ms_ / f.frames : 0.0;
  return f;
}

nlohmann::json to_json(const TrackFigures& f) {
  return {{"tracker", f.tracker},
          {"protocol", f.protocol},
          {"sequences", f.sequences},
          {"frames", f.frames},
          {"visible_frames", f.visible_frames},
          {"success_rate", f.success_rate},
          {"center_error_px", f.center_error_px},
          {"losses", f.losses},
          {"reacquire_frames",
           f.reacquire_frames ? nlohmann::json(*f.reacquire_frames) : nlohmann::json(nullptr)},
          {"never_reacquired", f.never_reacquired},
          {"identity_switches", f.identity_switches},
          {"ms_per_frame", f.ms_per_frame}};
}

}  // namespace osr::eval
