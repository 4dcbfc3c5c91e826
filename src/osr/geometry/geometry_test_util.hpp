#pragma once
// Seeded random poses and points for the geometry property tests.

#include <random>

#include "osr/geometry/rotation.hpp"
#include "osr/geometry/transform.hpp"

namespace osr::geometry::testing {

inline Transform random_transform(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  std::uniform_real_distribution<double> offset(-2.0, 2.0);
  return make_transform(rotation_zyx(angle(rng), angle(rng) / 2.0, angle(rng)),
                        Eigen::Vector3d(offset(rng), offset(rng), offset(rng)));
}

inline Eigen::Vector3d random_point(std::mt19937_64& rng, double extent = 5.0) {
  std::uniform_real_distribution<double> d(-extent, extent);
  return {d(rng), d(rng), d(rng)};
}

}  // namespace osr::geometry::testing
