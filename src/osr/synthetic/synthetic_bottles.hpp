#pragma once
// Simple synthetic bottle templates and frames, so that training, detection, the tests and the
// benchmark run with no data at all. A stand-in for the simulator's renderer (`osr sim
// templates`): a shaded cylinder with shoulder, neck and cap, lying on the ground, seen at a
// depression angle and turned by a rotation about the vertical, on background 0 as the
// chapter's templates are (§3.1.1). Deterministic: the same arguments give the same pixels.

#include <opencv2/core.hpp>
#include <random>
#include <vector>

namespace osr::synthetic {

struct BottleKind {
  double length = 0.85;        // body + neck + cap, as a share of the template width
  double diameter = 0.30;      // body diameter, share of the length
  double neck = 0.22;          // shoulder + neck + cap, share of the length
  double body_albedo = 0.75;   // 0 … 1: brightness of the body
  double label_albedo = 0.45;  // 0 … 1: brightness of the label band
  double cap_albedo = 0.95;    // 0 … 1
};

// The twelve kinds of the default set: lengths, thicknesses and shades of common bottles.
std::vector<BottleKind> default_bottle_kinds();

// One template (CV_8UC1, size), background 0. rotation: about the vertical, radians (0 = the
// bottle's axis along the image x axis, cap to the right); depression: camera angle below the
// horizon, radians (the component of the axis pointing away from the camera is foreshortened
// by sin(depression); the width across the axis is not).
cv::Mat render_bottle_template(const BottleKind& kind, double rotation, double depression,
                               cv::Size size = cv::Size(150, 110));

// kinds × rotations templates: every kind at rotations 0, 360/rotations, … degrees, with the
// depression angles 10°, 20°, 30°, 40° taken in turn across the kinds (the chapter's 12 × 36 =
// 432 set when kinds = 12 and rotations = 36).
std::vector<cv::Mat> synthetic_template_set(int kinds = 12, int rotations = 36,
                                            cv::Size size = cv::Size(150, 110));

// A textured ground (paving/soil-like: smoothed noise at two scales plus a light gradient),
// CV_8UC1, mean about 110.
cv::Mat synthetic_ground(cv::Size size, std::mt19937_64& rng);

// Pastes `tpl` resized by `scale` with its top-left at `top_left`. opaque: the whole window
// (background 0 included) replaces the frame; otherwise only the bottle's pixels (> 0) do.
// Returns the pasted window in frame pixels (clipped to the frame).
cv::Rect paste_template(cv::Mat& frame, const cv::Mat& tpl, cv::Point top_left, double scale,
                        bool opaque);

}  // namespace osr::synthetic
