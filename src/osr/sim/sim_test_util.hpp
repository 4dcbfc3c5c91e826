#pragma once
// Shared fixtures of the sim tests: the default head and a scene whose pedestrians stand still
// (so a point can be checked against where its pedestrian was).

#include "osr/geometry/standard_pose.hpp"
#include "osr/io/head_config.hpp"
#include "osr/sim/scene.hpp"

namespace osr::sim::testing {

inline Scene still_scene(std::uint64_t seed, std::optional<Light> light = std::nullopt) {
  SceneOptions o;
  o.light = light;
  Scene s = make_street_scene(seed, o);
  for (auto& p : s.pedestrians) {
    p.speed = 0.0;
    p.x = 2.2;  // in the LRF's and cameras' view
  }
  s.set_time(0.0);
  return s;
}

inline constexpr double kImageTilt = geometry::kStandardTilt;  // the images' default

}  // namespace osr::sim::testing
