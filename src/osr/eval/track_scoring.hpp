#pragma once
// The tracking figures of `osr eval track`, accumulated frame by frame for one tracker over
// several sequences: success_rate (frames with IoU ≥ min_iou while the target is visible),
// center_error_px (median, over visible frames with a box), losses, reacquire_frames (median
// frames from a loss to the next frame with IoU ≥ min_iou), identity_switches (changes of the
// identity on the box that covers the target).

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace osr::eval {

// One frame as the scorer sees it.
struct ScoredFrame {
  std::optional<cv::Rect2d> truth;  // the target's truth box (nullopt: not in the image)
  bool visible = false;             // the target is seen enough to be tracked
  std::optional<cv::Rect2d> box;    // what the tracker reports
  int id = -1;                      // its identity (−1: none)
  bool lost = false;                // the tracker declared (or the protocol found) a loss here
  double ms = 0;                    // time spent on the frame
};

struct TrackFigures {
  std::string tracker;
  std::string protocol;  // how it was run (first box, re-initialisation, detector)
  int sequences = 0;
  int frames = 0;
  int visible_frames = 0;
  double success_rate = 0;
  double center_error_px = 0;  // median; 0 when no frame had a box
  int losses = 0;
  std::optional<double> reacquire_frames;  // median; nullopt when no loss was followed by one
  int never_reacquired = 0;                // losses not recovered before the sequence ended
  int identity_switches = 0;
  double ms_per_frame = 0;  // mean
};

class TrackScorer {
 public:
  TrackScorer(std::string tracker, std::string protocol, double min_iou = 0.5);
  void begin_sequence();
  void add(const ScoredFrame& frame);
  TrackFigures figures() const;

 private:
  TrackFigures f_;
  double min_iou_;
  int success_ = 0;
  double total_ms_ = 0;
  std::vector<double> centre_errors_, reacquire_;
  int lost_at_ = -1;  // frame of the loss not yet recovered in this sequence
  int frame_ = 0;     // within the sequence
  int last_id_ = -1;
};

nlohmann::json to_json(const TrackFigures& figures);

}  // namespace osr::eval
