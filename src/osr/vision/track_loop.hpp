#pragma once
// The chapter's detect → confirm → track → re-detect loop (§3.1.3, ALGORITHMS.md §4.1–4.3):
// search the frame with the detector; a candidate seen at a consistent place over
// confirm_frames frames (among several, the one nearest the centre of the lower image edge)
// becomes the target; CAMSHIFT follows it, the detector runs every detect_every frames to
// confirm and re-centre it; a lost target goes back to detection and keeps its identity when
// it comes back where expected (object_identities.hpp), other litter keeping its own.
//
// The detector is any callable from a BGR frame to boxes, so the loop does not care which
// detector runs (the eigenspace one, a cascade, a fake in tests). No I/O.

#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "osr/vision/camshift_tracker.hpp"
#include "osr/vision/object_identities.hpp"

namespace osr::vision {

// Boxes (x, y, w, h in the given image's pixels) of the objects found in a CV_8UC3 BGR image:
// the whole frame, or (while tracking, detect_near_track) a region of it of one of three sizes.
using BoxDetector = std::function<std::vector<cv::Rect2d>(const cv::Mat& bgr)>;

enum class LoopState {
  kSearch,   // no target: the detector runs on every frame
  kConfirm,  // a candidate seen on fewer than confirm_frames consecutive frames
  kTrack,    // CAMSHIFT follows the target
  kLost,     // the target was lost; the detector searches for it (or another) again
};

// "search", "confirm", "track", "lost".
const char* to_string(LoopState state);

// The region the detector sees while tracking `box` (see TrackLoopOptions::detect_near_track).
cv::Rect detection_region(const cv::Rect2d& box, cv::Size frame, double margin);

struct TrackLoopOptions {
  int confirm_frames = 3;    // consecutive detections at a consistent place to confirm
  double confirm_iou = 0.3;  // consecutive detections of a candidate overlap at least this
  int detect_every = 20;     // while tracking, the detector runs every this many frames
  double agree_iou = 0.3;    // a detection overlapping the track this much confirms it
  // The detector disagrees when it finds something near the track (within the identity gate)
  // but nothing overlapping it by agree_iou: lost after this many runs in a row.
  int max_disagreements = 2;
  // The detector finds nothing near the track: lost after this many runs in a row (a detector
  // of low recall should not end good tracks; 0: never).
  int max_misses = 6;
  // After a loss, also look for the lost target with its own hue model where it is expected
  // (CamShiftTracker::find_again); a find counts as a detection of it.
  bool colour_reacquire = true;
  // While tracking, the detector sees only a region around the track (the loop's speed): the
  // smallest of W/4×H/4, W/2×H/2 and W×H that holds the box grown by detect_margin × its size
  // on every side, centred on it and shifted inside the frame. false: the whole frame.
  bool detect_near_track = true;
  double detect_margin = 0.5;
  int lost_patience_frames = 15;  // after a loss, only the lost target is looked for this long
  CamShiftOptions tracker;
  IdentityOptions identities;
  std::string validate() const;
};

// One frame of the loop.
struct LoopFrame {
  int index = 0;
  LoopState state = LoopState::kSearch;
  int id = -1;                          // the target's (or candidate's) identity; −1 when none
  std::optional<cv::Rect2d> box;        // its box; nullopt in search and lost
  LossReason loss = LossReason::kNone;  // why the track was lost on this frame
  bool detector_ran = false;
};

class TrackLoop {
 public:
  // `detector` may be empty: the loop then only tracks from start() and a lost target stays
  // lost. Throws InvalidOptions on invalid options.
  explicit TrackLoop(BoxDetector detector, const TrackLoopOptions& options = {});

  // Tracks from a given box of the first frame (no confirmation), as OpenCV's samples do.
  // ContractViolation when the box lies outside the frame.
  LoopFrame start(const cv::Mat& bgr, const cv::Rect2d& box);
  // The next frame (CV_8UC3 BGR, one size for the whole run).
  LoopFrame step(const cv::Mat& bgr);

  LoopState state() const { return state_; }
  const ObjectIdentities& identities() const { return identities_; }
  const CamShiftTracker& tracker() const { return tracker_; }

 private:
  LoopFrame search(const cv::Mat& bgr, LoopFrame f);
  LoopFrame confirm(const cv::Mat& bgr, LoopFrame f);
  LoopFrame track(const cv::Mat& bgr, LoopFrame f);
  // Picks a candidate among this frame's detections: the lost target if it is back, else the
  // one nearest the lower edge's centre.
  LoopFrame choose(const std::vector<cv::Rect2d>& boxes, const std::vector<int>& ids,
                   cv::Size image, LoopFrame f);
  LoopFrame begin_tracking(const cv::Mat& bgr, const cv::Rect2d& box, int id, LoopFrame f);

  BoxDetector detector_;
  TrackLoopOptions options_;
  CamShiftTracker tracker_;
  ObjectIdentities identities_;
  LoopState state_ = LoopState::kSearch;
  int frame_ = -1;
  int target_id_ = -1;    // tracked or candidate id
  int lost_id_ = -1;      // the last target lost, looked for first
  int lost_frame_ = -1;   // when it was lost
  cv::Rect2d candidate_;  // the candidate's last detection
  int confirmations_ = 0;
  int since_detection_ = 0;
  int disagreements_ = 0;
  int misses_ = 0;
  // This frame's candidates: the detector's boxes and their ids, plus the lost target found
  // again by colour.
  void candidates(const cv::Mat& bgr, std::vector<cv::Rect2d>& boxes, std::vector<int>& ids,
                  LoopFrame& f);
};

}  // namespace osr::vision
