#include "osr/vision/camshift_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "osr/core/error.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::vision {

std::string CamShiftOptions::validate() const {
  if (const std::string e = hue.validate(); !e.empty()) return "hue: " + e;
  if (const std::string e = loss.validate(); !e.empty()) return "loss: " + e;
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(epsilon_px > 0)) return "epsilon_px must be > 0";
  if (!(region_margin >= 0)) return "region_margin must be >= 0";
  if (!(scale_smoothing > 0 && scale_smoothing <= 1)) return "scale_smoothing must lie in (0, 1]";
  if (!(search_margin >= 0)) return "search_margin must be >= 0";
  if (!(reacquire_fraction >= 0 && reacquire_fraction <= 1))
    return "reacquire_fraction must lie in [0, 1]";
  return {};
}

CamShiftTracker::CamShiftTracker(const CamShiftOptions& options) : options_(options) {
  require_valid(options_, "CamShiftTracker");
}

namespace {

cv::Rect grown(const cv::Rect& r, double margin, cv::Size image) {
  const int dx = static_cast<int>(std::ceil(margin * r.width));
  const int dy = static_cast<int>(std::ceil(margin * r.height));
  return cv::Rect(r.x - dx, r.y - dy, r.width + 2 * dx, r.height + 2 * dy) &
         cv::Rect({0, 0}, image);
}

bool at_border(const cv::Point2d& c, const cv::Size2d& margin, cv::Size image) {
  return c.x < margin.width || c.y < margin.height || c.x > image.width - margin.width ||
         c.y > image.height - margin.height;
}

}  // namespace

TrackStep CamShiftTracker::init(const cv::Mat& bgr, const cv::Rect2d& box) {
  OSR_CHECK(bgr.type() == CV_8UC3 && !bgr.empty(), "CamShiftTracker::init: frame must be CV_8UC3");
  const cv::Rect image({0, 0}, bgr.size());
  const cv::Rect start = cv::Rect(box) & image;
  OSR_CHECK(start.area() > 0, "CamShiftTracker::init: the box lies outside the frame");
  frame_size_ = bgr.size();
  cv::cvtColor(bgr(start), hsv_, cv::COLOR_BGR2HSV);
  model_ = make_hue_model(hsv_, cv::Rect({0, 0}, start.size()), options_.hue);
  window_ = start;
  initial_area_px_ = start.area();
  initial_mass_px_ = 0;  // no loss test against a mass not yet measured
  initial_mean_ = 0;
  border_frames_ = 0;
  scale_ = 1;
  tracking_ = true;
  last_loss_ = LossReason::kNone;
  TrackStep s = step(bgr, image);
  if (s.lost()) {
    tracking_ = false;
    last_loss_ = s.loss;
    return s;
  }
  // The first step fixes the references the box and the loss rules measure against.
  initial_mass_px_ = s.mass_px;
  initial_area_px_ = s.window.area();
  initial_mean_ = s.mean_probability;
  reference_size_ = box.size();
  box_offset_ = box_centre(box) - blob_centre_;
  scale_ = 1;
  s.box = box;
  return s;
}

TrackStep CamShiftTracker::update(const cv::Mat& bgr) {
  OSR_CHECK(bgr.type() == CV_8UC3 && bgr.size() == frame_size_,
            "CamShiftTracker::update: frame must be CV_8UC3 of the first frame's size");
  if (!tracking_) {
    TrackStep s;
    s.loss = last_loss_ == LossReason::kNone ? LossReason::kLowMass : last_loss_;
    return s;
  }
  TrackStep s = step(bgr, grown(window_, options_.region_margin, bgr.size()));
  if (s.lost()) {
    tracking_ = false;
    last_loss_ = s.loss;
  }
  return s;
}

std::optional<cv::Rect2d> CamShiftTracker::find_again(const cv::Mat& bgr,
                                                      const cv::Rect2d& expected) {
  OSR_CHECK(bgr.type() == CV_8UC3 && bgr.size() == frame_size_,
            "CamShiftTracker::find_again: frame must be CV_8UC3 of the first frame's size");
  if (!has_model()) return std::nullopt;
  const cv::Rect image({0, 0}, bgr.size());
  // The blob's window: the expected box less the box's offset from the blob, at its scale.
  const cv::Point2d blob = box_centre(expected) - box_offset_ * scale_;
  const cv::Size2d side(std::sqrt(initial_area_px_) * scale_, std::sqrt(initial_area_px_) * scale_);
  cv::Rect w = cv::Rect(cv::Rect2d(blob.x - side.width / 2, blob.y - side.height / 2, side.width,
                                   side.height)) &
               image;
  if (w.area() == 0) return std::nullopt;
  const cv::Rect region = grown(w, options_.search_margin, bgr.size());
  if (probability_.size() != bgr.size()) probability_ = cv::Mat::zeros(bgr.size(), CV_8UC1);
  else probability_.setTo(0);
  cv::cvtColor(bgr(region), hsv_, cv::COLOR_BGR2HSV);
  cv::Mat p = probability_(region);
  back_project(hsv_, model_, p);
  cv::meanShift(probability_, w,
                cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT,
                                 options_.max_iterations, options_.epsilon_px));
  w &= image;
  if (w.area() == 0) return std::nullopt;
  const double mass = cv::sum(probability_(w))[0] / 255.0;
  const double mean = mass / w.area();
  const double f = options_.reacquire_fraction;
  if (mass < f * initial_mass_px_ * scale_ * scale_ || mean < f * initial_mean_) return std::nullopt;
  const cv::Point2d c = cv::Point2d(w.x + w.width / 2.0, w.y + w.height / 2.0) + box_offset_ * scale_;
  const cv::Size2d size(reference_size_.width * scale_, reference_size_.height * scale_);
  return cv::Rect2d(c.x - size.width / 2, c.y - size.height / 2, size.width, size.height);
}

TrackStep CamShiftTracker::resume(const cv::Mat& bgr, const cv::Rect2d& box) {
  OSR_CHECK(has_model(), "CamShiftTracker::resume: no hue model (init first)");
  const cv::Rect start = cv::Rect(box) & cv::Rect({0, 0}, bgr.size());
  OSR_CHECK(start.area() > 0, "CamShiftTracker::resume: the box lies outside the frame");
  window_ = start;
  border_frames_ = 0;
  tracking_ = true;
  last_loss_ = LossReason::kNone;
  blob_centre_ = box_centre(box) - box_offset_ * scale_;
  TrackStep s = step(bgr, grown(window_, options_.region_margin, bgr.size()));
  if (s.lost()) {
    tracking_ = false;
    last_loss_ = s.loss;
  }
  return s;
}

void CamShiftTracker::recentre(const cv::Rect2d& box) {
  if (!tracking_) return;
  const cv::Rect moved = cv::Rect(box) & cv::Rect({0, 0}, frame_size_);
  if (moved.area() == 0) return;
  window_ = moved;
  reference_size_ = cv::Size2d(box.width / scale_, box.height / scale_);
  // The blob stays where it was found; the box's centre is the detector's.
  box_offset_ = (box_centre(box) - blob_centre_) * (1.0 / scale_);
}

TrackStep CamShiftTracker::step(const cv::Mat& bgr, cv::Rect region) {
  if (probability_.size() != bgr.size())
    probability_ = cv::Mat::zeros(bgr.size(), CV_8UC1);
  else
    probability_.setTo(0);
  cv::cvtColor(bgr(region), hsv_, cv::COLOR_BGR2HSV);
  cv::Mat p = probability_(region);
  back_project(hsv_, model_, p);

  const cv::Point2d before = blob_centre_;
  cv::Rect w = window_ & cv::Rect({0, 0}, bgr.size());
  TrackStep s;
  if (w.area() == 0) {
    s.loss = LossReason::kCollapsed;
    return s;
  }
  s.blob = cv::CamShift(probability_, w,
                        cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT,
                                         options_.max_iterations, options_.epsilon_px));
  s.window = w;
  const double sum = w.area() > 0 ? cv::sum(probability_(w))[0] : 0.0;
  s.mass_px = sum / 255.0;
  s.mean_probability = w.area() > 0 ? s.mass_px / w.area() : 0.0;

  blob_centre_ = s.blob.center;
  const cv::Size2d box_size = reference_size_.area() > 0 ? reference_size_ * scale_
                                                          : cv::Size2d(w.width, w.height);
  const double f = options_.loss.border_fraction;
  border_frames_ = at_border(blob_centre_, box_size * f, bgr.size()) ? border_frames_ + 1 : 0;
  TrackEvidence e;
  e.mass_px = s.mass_px;
  e.mean_probability = s.mean_probability;
  e.window = w;
  e.shift = initial_mass_px_ > 0 ? blob_centre_ - before : cv::Point2d();
  e.border_frames = border_frames_;
  e.initial_mass_px = initial_mass_px_;
  e.initial_area_px = initial_area_px_;
  e.initial_mean_probability = initial_mean_;
  s.loss = check_loss(e, options_.loss);
  if (s.lost()) return s;

  window_ = w;
  if (initial_mass_px_ > 0) {
    const double a = options_.scale_smoothing;
    scale_ = (1 - a) * scale_ + a * std::sqrt(s.mass_px / initial_mass_px_);
  }
  const cv::Point2d c = blob_centre_ + box_offset_ * scale_;
  const cv::Size2d size(reference_size_.width * scale_, reference_size_.height * scale_);
  s.box = cv::Rect2d(c.x - size.width / 2, c.y - size.height / 2, size.width, size.height);
  return s;
}

}  // namespace osr::vision
