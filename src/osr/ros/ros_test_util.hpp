#pragma once
// A small simulated head for the ros tests: the default geometry with 160×120 cameras, so a
// stereo pair renders in milliseconds.

#include <memory>

#include "osr/geometry/pinhole_camera.hpp"
#include "osr/io/head_config.hpp"
#include "osr/sim/simulated_head.hpp"

namespace osr::ros::testing {

inline geometry::HeadGeometry small_head() {
  geometry::HeadGeometry g = io::default_head_geometry();
  g.left_intrinsics = geometry::scaled_to_width(g.left_intrinsics, 160);
  g.right_intrinsics = geometry::scaled_to_width(g.right_intrinsics, 160);
  return g;
}

inline std::unique_ptr<sim::SimulatedHead> small_simulated_head(std::uint64_t seed = 3) {
  sim::SimulatedHeadOptions o;
  o.camera.threads = 1;
  o.seed = seed;
  return std::make_unique<sim::SimulatedHead>(sim::make_street_scene(seed), small_head(),
                                              UrgParameters{}, o);
}

}  // namespace osr::ros::testing
