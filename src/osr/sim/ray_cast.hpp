#pragma once
// Ray casting against the analytic scene: the ground plane z = 0 and every primitive (boxes,
// spheres, capsules, litter as piecewise-conical surfaces of revolution), with bounding-sphere
// culling. The camera renderer and the LRF simulator both see the world through this.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <span>

#include "osr/sim/scene.hpp"

namespace osr::sim {

inline constexpr int kGroundPrimitive = -1;  // Hit::primitive of the ground plane
inline constexpr int kNoPrimitive = -2;      // Hit::primitive when nothing was hit

struct Ray {
  Eigen::Vector3d origin;     // Σw, m
  Eigen::Vector3d direction;  // Σw, unit
};

struct Hit {
  double t = std::numeric_limits<double>::infinity();  // m along the ray
  int primitive = kNoPrimitive;  // index into Scene::primitives, or kGroundPrimitive
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // Σw, unit, facing against the ray
  // Hit point in the primitive's frame (worn litter: the matching point of its round shape).
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  bool hit() const { return primitive != kNoPrimitive; }
};

// The nearest hit along `ray` closer than t_max. With `candidates`, only those primitives (and
// the ground) are tested; `skip` is a primitive index to ignore (a transparent body seen
// through), or kNoPrimitive.
Hit cast_ray(const Scene& scene, const Ray& ray, double t_max, std::span<const int> candidates = {},
             bool use_candidates = false, int skip = kNoPrimitive);

// True when anything lies on `ray` closer than t_max (shadow test); candidates as above.
bool any_hit(const Scene& scene, const Ray& ray, double t_max, std::span<const int> candidates = {},
             bool use_candidates = false);

// The label of what a hit hit (Label values; objects 100 + k).
std::uint32_t hit_label(const Scene& scene, const Hit& hit);

// Distance (m) from p (Σw) to the surface of one primitive (or the ground).
double surface_distance(const Scene& scene, int primitive, const Eigen::Vector3d& p_world);
// Distance from p to the nearest surface that carries `label`; infinity when none does.
double distance_to_label(const Scene& scene, std::uint32_t label, const Eigen::Vector3d& p_world);

}  // namespace osr::sim
