#pragma once
// When a CAMSHIFT track is lost (ALGORITHMS.md §4.3): too little probability mass in the window,
// too low a mean probability, a window that collapses or explodes, a jump beyond the motion the
// target can make between frames, or a blob centre held at the image border (the target leaving
// the image). A lost track goes back to detection; it never drifts on over the background.

#include <opencv2/core.hpp>
#include <string>

namespace osr::vision {

enum class LossReason {
  kNone,               // tracking
  kLowMass,            // M00/255 below min_mass_px or min_mass_fraction of its initial value
  kLowProbability,     // mean P in the window too low (absolute, or against its initial value)
  kCollapsed,          // window side below min_side_px
  kExploded,           // window area above max_growth × its initial area
  kJumped,             // centre moved more than the plausible motion between two frames
  kAtBorder,           // blob centre at the border for more than max_border_frames
  kDetectorDisagrees,  // the detector ran and found nothing where the track is (the loop's)
};

// "none", "low_mass", "low_probability", "collapsed", "exploded", "jumped", "at_border",
// "detector_disagrees".
const char* to_string(LossReason reason);

struct LossOptions {
  double min_mass_px = 40;          // M00/255 below this: lost ([INF] §4.3 says ~150 at 512²)
  double min_mass_fraction = 0.25;  // … or below this share of the mass at initialisation
  // Mean P/255 in the window below min_mean_probability, or below min_mean_fraction of its
  // value at initialisation. §4.3's 30/255 suits a face, all hue; a bottle's hue lies on its
  // label and cap only, so the floor is lower and the relative test does the work.
  double min_mean_probability = 8.0 / 255.0;
  double min_mean_fraction = 0.3;
  int min_side_px = 8;      // window width or height below this: collapsed
  double max_growth = 6.0;  // window area above this × the initial area: exploded
  // Plausible motion between two frames: max_jump_px + max_jump_sizes × the window's larger
  // side (a near target moves more pixels for the same robot motion).
  double max_jump_px = 20;
  double max_jump_sizes = 0.75;
  // The blob's centre nearer the image border than border_fraction × the box's size (the
  // target half out of the image, leaving) for more than max_border_frames frames: lost. A
  // target merely touching the border (the robot close to it) is still tracked.
  double border_fraction = 0.3;
  int max_border_frames = 1;
  std::string validate() const;
};

// What the tracker measured on one frame and what it started from.
struct TrackEvidence {
  double mass_px = 0;                   // M00/255 in the converged window
  double mean_probability = 0;          // mean P/255 in the converged window
  cv::Rect window;                      // converged window
  cv::Point2d shift;                    // centre now − centre on the previous frame, px
  int border_frames = 0;  // consecutive frames the blob centre lay at the image border
  double initial_mass_px = 0;           // at initialisation
  double initial_area_px = 0;           // window area at initialisation
  double initial_mean_probability = 0;  // mean P/255 at initialisation
};

// The first reason that holds, in the order of LossReason; kNone when the track holds.
LossReason check_loss(const TrackEvidence& evidence, const LossOptions& options);

}  // namespace osr::vision
