#pragma once
// Cheap, recall-first proposals for the litter cascade (issue 11): blobs that stand out from the
// ground around them in lightness or in colour. The ground is estimated by a median filter far
// larger than the litter, at two scales; a pixel whose CIELAB colour lies far from that
// estimate is "not ground". Connected regions of such pixels, found separately for brighter,
// darker and more colourful pixels (a cast shadow is darker but not more colourful, so a sunlit
// bottle's box need not swallow its shadow), give the boxes. The trained verifier
// (litter_verifier.hpp) decides which of them are litter.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace osr::vision {

struct ProposalOptions {
  // Ground estimate: median over windows of about these sizes, in frame pixels (one set of
  // blobs per size; a blob larger than the window would fade into its own ground estimate).
  // Thresholds chosen on tuning seeds 500–539 (docs/vision.md): 9 / 8 beat 14 / 12 and 6 / 6.
  std::vector<int> ground_windows = {48, 144};
  double lightness_contrast = 9;  // |ΔL*| ≥ this (L* 0 … 100 scaled to 0 … 255) marks a pixel
  double colour_contrast = 8;     // ‖Δ(a*, b*)‖ ≥ this (8-bit Lab units) marks a pixel
  int work_width = 480;           // the frame is searched at this width (aspect kept; 320 before)
  int min_side = 6;               // frame pixels: smaller boxes are dropped
  double max_side_fraction = 0.6;  // boxes wider or taller than this share of the frame: dropped
  double dedupe_iou = 0.85;        // a box overlapping an earlier one this much is a repeat
  // A standing bottle or a can often splits into blobs stacked one above the other (a bright
  // cap or label over a darker or clear body): two boxes whose columns overlap by this share
  // of the narrower one and whose rows lie at most stack_gap × the taller one's height apart
  // also give their union (0 = no unions).
  double stack_overlap = 0.5;
  double stack_gap = 0.3;
  // The same for boxes side by side (a lying bottle's cap or label beside its clear body):
  // rows overlapping by stack_overlap, columns at most stack_gap × the wider one apart. Off:
  // on tuning seeds 500–539 it cost P 0.845 → 0.793 and R 0.722 → 0.689 (more pieces).
  bool join_sideways = false;
  // Textured ground (gravel, grass) contrasts with itself as litter does: a pixel is marked
  // only where its contrast also reaches texture_gain × the ground's own mean |ΔL*| (and
  // ‖Δ(a*, b*)‖) around it, a median over the same windows (0 = off, the fixed thresholds).
  // Off: the street model retrained with 2 scored P / R 0.907 / 0.877 on the paved tuning
  // seeds 500–539 (0.912 / 0.882 without), though 0.903 / 0.882 with soil and gravel (0.873 /
  // 0.844) and a third fewer proposals there (docs/vision.md).
  double texture_gain = 0.0;
  std::string validate() const;
};

// Boxes (frame pixels, x y w h) in a CV_8UC3 BGR frame, in no particular order.
std::vector<cv::Rect> litter_proposals(const cv::Mat& bgr, const ProposalOptions& options = {});

}  // namespace osr::vision
