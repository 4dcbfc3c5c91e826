#pragma once
// The cameras' stereo on a tracked target within 2 m (ALGORITHMS.md §8: Birchfield–Tomasi,
// designed for that range): whether the target's box holds an object standing out of the
// floor, and where. A camera detection of something flat — a leaf, a paper, a shadow — has no
// object pixels above the floor, so it is dropped before the LRF spends a tilt sweep on it.

#include "osr/geometry/head_geometry.hpp"
#include "osr/pipeline/pipeline.hpp"
#include "osr/stereo/bt_matcher.hpp"
#include "osr/stereo/target_position.hpp"

namespace osr::pipeline {

struct StereoCheckOptions {
  double min_depth_m = 0.4;  // the nearest depth matched (sets the disparity range)
  // m, Σr: an object's measured centre lies at least this high. The smallest item of the
  // litter catalogue lying down has its centre 2.75 cm up; a leaf's is on the floor (stereo
  // finds a few of its pixels "above" the floor in the noise, a centre near 0).
  double min_centre_height_m = 0.015;
  int threads = 2;
  stereo::TargetOptions target;
  std::string validate() const;
};

// The pipeline's StereoCheck on `head`'s camera pair: rectification maps made once, then per
// call the Birchfield–Tomasi matcher over the pair and stereo::measure_target on the box (Σr
// centre; nullopt when no object pixels stand out of the floor or their centre lies below
// min_centre_height_m). Throws InvalidOptions on bad
// options; the geometry is copied.
StereoCheck stereo_check(const geometry::HeadGeometry& head,
                         const StereoCheckOptions& options = {});

}  // namespace osr::pipeline
