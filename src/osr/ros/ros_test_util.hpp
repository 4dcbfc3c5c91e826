#pragma once
// A small simulated head for the ros tests: the default geometry with 160×120 cameras, so a
// stereo pair renders in milliseconds.

#include <memory>

#include "osr/io/head_config.hpp"
#include "osr/sim/simulated_head.hpp"

namespace osr::ros::testing {

inline geometry::HeadGeometry small_head() {
  geometry::HeadGeometry g = io::default_head_geometry();
  for (geometry::CameraIntrinsics* c : {&g.left_intrinsics, &g.right_intrinsics}) {
    c->width = 160;
    c->height = 120;
    c->scale_x /= 4;
    c->scale_y /= 4;
    c->cx = 79.5;
    c->cy = 59.5;
  }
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
