#include "osr/eval/peer_trackers.hpp"

#include <chrono>
#include <opencv2/tracking.hpp>

#include "osr/vision/subspace_detector.hpp"

namespace osr::eval {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

cv::Ptr<cv::Tracker> make_peer(Peer p) {
  if (p == Peer::kCsrt) return cv::TrackerCSRT::create();
  return cv::TrackerKCF::create();
}

// OpenCV's trackers take integer boxes wholly inside the image.
cv::Rect inside(const cv::Rect2d& b, cv::Size image) {
  return cv::Rect(b) & cv::Rect({0, 0}, image);
}

}  // namespace

const char* to_string(Peer p) { return p == Peer::kCsrt ? "opencv_csrt" : "opencv_kcf"; }

const char* peer_protocol() {
  return "from the first visible truth box; after a failure (update() false, or no overlap with "
         "the visible target) re-initialised from the truth on the next visible frame (OTB/VOT "
         "re-initialisation), that frame scored without a box";
}

namespace {

class PeerRunner : public SequenceRunner {
 public:
  explicit PeerRunner(Peer peer) : peer_(peer) {}
  ScoredFrame step(const TruthFrame& in) override {
    ScoredFrame f;
    f.truth = in.truth;
    f.visible = in.visible;
    f.id = 1;
    const auto t0 = Clock::now();
    if (need_init) {
      if (in.visible && in.truth) {
        const cv::Rect b = inside(*in.truth, in.bgr.size());
        if (b.area() > 0) {
          tracker_ = make_peer(peer_);
          tracker_->init(in.bgr, b);
          if (!started_) f.box = cv::Rect2d(b);  // the first box is given, not a re-start
          started_ = true;
          need_init = false;
        }
      }
    } else {
      cv::Rect b;
      const bool ok = tracker_->update(in.bgr, b);
      const bool off =
          in.visible && in.truth && vision::intersection_over_union(cv::Rect2d(b), *in.truth) <= 0;
      if (!ok || off) {
        f.lost = true;
        need_init = true;
      } else {
        f.box = cv::Rect2d(b);
      }
    }
    f.ms = ms_since(t0);
    return f;
  }

 private:
  Peer peer_;
  cv::Ptr<cv::Tracker> tracker_;
  bool need_init = true, started_ = false;
};

class LoopRunner : public SequenceRunner {
 public:
  LoopRunner(const vision::BoxDetector& detector, const vision::TrackLoopOptions& options)
      : loop_(detector, options) {}
  ScoredFrame step(const TruthFrame& in) override {
    ScoredFrame f;
    f.truth = in.truth;
    f.visible = in.visible;
    const auto t0 = Clock::now();
    if (started_ || (in.visible && in.truth)) {
      const vision::LoopFrame r = started_ ? loop_.step(in.bgr) : loop_.start(in.bgr, *in.truth);
      started_ = true;
      f.box = r.box;
      f.id = r.id;
      f.lost = r.loss != vision::LossReason::kNone;
    }
    f.ms = ms_since(t0);
    return f;
  }

 private:
  vision::TrackLoop loop_;
  bool started_ = false;
};

}  // namespace

std::unique_ptr<SequenceRunner> make_peer_runner(Peer peer) {
  return std::make_unique<PeerRunner>(peer);
}

std::unique_ptr<SequenceRunner> make_loop_runner(const vision::BoxDetector& detector,
                                                 const vision::TrackLoopOptions& options) {
  return std::make_unique<LoopRunner>(detector, options);
}

}  // namespace osr::eval
