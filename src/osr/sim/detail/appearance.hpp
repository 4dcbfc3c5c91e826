#pragma once
// Surface appearance and lighting of the simulated street (sim-internal): textures of ground,
// facades, kerb and litter, sun + sky shading with hard shadows, see-through PET.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "osr/sim/ray_cast.hpp"
#include "osr/sim/scene.hpp"

namespace osr::sim::detail {

// Primitives that may shadow each cell of a grid on the ground (a directional sun casts each
// primitive's shadow into a bounded region of z = 0), so ground points test only those.
class ShadowGrid {
 public:
  ShadowGrid(const Scene& scene, double cell = 0.25);
  // Candidates for a ground point (x, y); `all` set when the point is off the grid.
  const std::vector<int>& at(double x, double y, bool& all) const;

 private:
  double x0_ = -8, y0_ = -14, cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;
  std::vector<int> empty_;
};

// Linear radiance seen along `ray` at `hit` (sky when nothing was hit). `grid` may be null.
// `depth` limits see-through recursion.
Eigen::Vector3f shade(const Scene& scene, const Ray& ray, const Hit& hit, const ShadowGrid* grid,
                      bool shadows, int depth = 0);

// 64-bit mix (splitmix64 finaliser).
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// An approximately standard-normal value from a hash (sum of four 16-bit uniforms, Irwin–Hall).
inline float hash_gaussian(std::uint64_t h) {
  const float s = static_cast<float>((h & 0xFFFF) + ((h >> 16) & 0xFFFF) + ((h >> 32) & 0xFFFF) +
                                     ((h >> 48) & 0xFFFF));
  return (s / 65535.0f - 2.0f) * 1.7320508f;  // variance of the sum of 4 U(0,1) is 1/3
}

}  // namespace osr::sim::detail
