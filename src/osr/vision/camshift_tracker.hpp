#pragma once
// CAMSHIFT on hue (the chapter's §3.1.3, ALGORITHMS.md §4.6–4.8): the target's hue model, its
// back-projection inside a calculation region around the last window, OpenCV's CamShift (the
// reference implementation of mean shift and the window adaptation), and what is ours around
// it: the region, the box reported in the target's own proportions, and the loss rules of
// §4.3 (track_loss.hpp). No I/O; one tracker per target, not thread-safe.

#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "osr/vision/hue_model.hpp"
#include "osr/vision/track_loss.hpp"

namespace osr::vision {

struct CamShiftOptions {
  HueModelOptions hue;
  int max_iterations = 10;  // mean-shift iterations per frame (the demo's 10)
  double epsilon_px = 1.0;  // stop when the window moves less (the demo's 1 px)
  // Calculation region: the window grown by this × its size on every side (§4.8 step 4); P is
  // computed only there. The whole image on the first frame.
  double region_margin = 0.75;
  // The reported box's scale follows √(mass / initial mass), smoothed with this weight of the
  // new value per frame (partial views and noise should not make it pump).
  double scale_smoothing = 0.2;
  double search_margin = 1.0;       // find_again's region: the expected box grown by this × size
  double reacquire_fraction = 0.5;  // find_again's acceptance, of the initial mass and mean
  LossOptions loss;
  std::string validate() const;
};

// One frame of tracking.
struct TrackStep {
  // The target's box (x, y, w, h, frame pixels): the initial box moved with the colour blob and
  // scaled by √(mass / initial mass), so it keeps the target's proportions even where only its
  // label or cap carries hue.
  cv::Rect2d box;
  cv::RotatedRect blob;         // CamShift's oriented blob (±2σ extents, §4.9 [IMPL])
  cv::Rect window;              // next search window
  double mass_px = 0;           // M00/255 in the window
  double mean_probability = 0;  // mean P/255 in the window
  LossReason loss = LossReason::kNone;
  bool lost() const { return loss != LossReason::kNone; }
};

class CamShiftTracker {
 public:
  // Throws InvalidOptions on invalid options.
  explicit CamShiftTracker(const CamShiftOptions& options = {});

  // Learns the hue model from `box` of a CV_8UC3 BGR frame and runs one CAMSHIFT step there
  // over the whole image. A box outside the frame is a ContractViolation. A box with too little
  // hue to follow comes back lost (kLowMass); tracking() is then false.
  TrackStep init(const cv::Mat& bgr, const cv::Rect2d& box);

  // One frame (CV_8UC3 BGR, the size of the first; asserted). After a loss it keeps reporting
  // the loss until init() again.
  TrackStep update(const cv::Mat& bgr);

  // Moves the track onto a box the detector confirmed (same hue model, new reference size and
  // offset), so the next update starts there.
  void recentre(const cv::Rect2d& box);

  // After a loss: looks for the target again with its own hue model near `expected` (its
  // predicted box): mean shift from there inside a region grown by search_margin; the box
  // where the colour blob is found again with at least reacquire_fraction of the initial mass
  // and mean probability, else nullopt. Does not resume tracking (resume() does).
  std::optional<cv::Rect2d> find_again(const cv::Mat& bgr, const cv::Rect2d& expected);
  // Resumes tracking at `box` with the hue model it had (no relearning: after an occlusion the
  // box may still hold part of the occluder).
  TrackStep resume(const cv::Mat& bgr, const cv::Rect2d& box);

  bool tracking() const { return tracking_; }
  bool has_model() const { return !model_.empty() && initial_mass_px_ > 0; }
  const HueModel& model() const { return model_; }
  const CamShiftOptions& options() const { return options_; }
  // The last probability image (CV_8UC1; zero outside the last calculation region).
  const cv::Mat& probability() const { return probability_; }

 private:
  TrackStep step(const cv::Mat& bgr, cv::Rect region);

  CamShiftOptions options_;
  HueModel model_;
  cv::Mat hsv_, probability_;
  cv::Size frame_size_;
  cv::Rect window_;
  cv::Point2d blob_centre_;     // last blob centre
  cv::Point2d box_offset_;      // box centre − blob centre at scale 1
  cv::Size2d reference_size_;   // box size at scale 1
  double initial_mass_px_ = 0;  // mass at scale 1
  double initial_area_px_ = 0;  // window area at initialisation
  double initial_mean_ = 0;     // mean P/255 at initialisation
  double scale_ = 1;            // smoothed √(mass / initial mass)
  int border_frames_ = 0;
  bool tracking_ = false;
  LossReason last_loss_ = LossReason::kNone;
};

}  // namespace osr::vision
