#pragma once
// A simulated stereo pair with its truth: the street rendered by both head cameras, the left
// view's true disparity (ray cast depth, f·B/Z) and the mask of pixels the right camera also
// sees (not occluded, inside its image), plus the scene truth (the litter's boxes and centres).

#include <cstdint>
#include <opencv2/core.hpp>

#include "osr/geometry/head_geometry.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/truth.hpp"

namespace osr::eval {

struct SimStereoPair {
  cv::Mat left, right;  // CV_8UC3 BGR, as rendered (the default head needs no rectification)
  cv::Mat truth;        // CV_32FC1 left-view disparity, px; 0 where the ray meets no surface
  cv::Mat nonoccluded;  // CV_8UC1: 1 where the right camera sees the same point
  sim::SceneTruth scene_truth;
};

// Renders `scene` at `angles` (robot at the origin) with sensor noise from `seed`. The head
// must be an ideal rectified pair (no distortion, parallel axes): its truth is f·B/Z.
SimStereoPair simulate_stereo_pair(const sim::Scene& scene, const geometry::HeadGeometry& head,
                                   const geometry::MotorAngles& angles, std::uint64_t seed);

}  // namespace osr::eval
