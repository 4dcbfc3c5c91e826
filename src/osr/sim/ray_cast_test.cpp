#include "osr/sim/ray_cast.hpp"

#include <gtest/gtest.h>

#include <random>

#include "osr/core/point_grid.hpp"

namespace osr::sim {
namespace {

// A hit point must lie on the surface it reports; the ray caster and surface_distance are
// independent computations (quadratic roots vs. 2-D outline distance).
TEST(RayCastTest, EveryHitLiesOnTheSurfaceItReports) {
  const Scene scene = make_street_scene(11);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits_by_shape[4] = {0, 0, 0, 0};
  int ground_hits = 0;
  for (int i = 0; i < 20000; ++i) {
    // Rays from above the street aimed at random primitives' bounding spheres.
    const Primitive& target =
        scene.primitives[static_cast<std::size_t>(i) % scene.primitives.size()];
    const Eigen::Vector3d origin(u(rng) * 0.5, u(rng) * 0.5, 0.4 + 0.3 * (u(rng) + 1));
    const Eigen::Vector3d aim =
        target.bound_centre + target.bound_radius * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Ray ray{origin, (aim - origin).normalized()};
    const Hit hit = cast_ray(scene, ray, 100.0);
    if (!hit.hit()) continue;
    const Eigen::Vector3d p = origin + hit.t * ray.direction;
    ASSERT_LT(surface_distance(scene, hit.primitive, p), 1e-7) << "ray " << i;
    EXPECT_LT(hit.normal.dot(ray.direction), 0.0);
    if (hit.primitive == kGroundPrimitive)
      ++ground_hits;
    else
      ++hits_by_shape[static_cast<int>(
          scene.primitives[static_cast<std::size_t>(hit.primitive)].shape)];
  }
  EXPECT_GT(ground_hits, 100);
  for (int s = 0; s < 4; ++s) EXPECT_GT(hits_by_shape[s], 20) << "shape " << s;
}

TEST(RayCastTest, RayDownOntoAStandingCanHitsItsTop) {
  SceneOptions o;
  o.bottles = 0;
  o.cans = 1;
  o.standing_fraction = 1.0;
  o.pedestrians = o.clutter = 0;
  const Scene scene = make_street_scene(3, o);
  const LitterObject& can = scene.litter.at(0);
  const double length = litter_catalog()[static_cast<std::size_t>(can.kind)].length;
  const Ray ray{can.base_world + Eigen::Vector3d(0, 0, 1.0), -Eigen::Vector3d::UnitZ()};
  const Hit hit = cast_ray(scene, ray, 10);
  ASSERT_TRUE(hit.hit());
  EXPECT_EQ(hit_label(scene, hit), kLabelObjectBase);
  EXPECT_NEAR(hit.t, 1.0 - length, 1e-9);
  EXPECT_NEAR(hit.normal.z(), 1.0, 1e-9);
  // Beside the can the same ray reaches the floor at z = 0.
  const Ray beside{ray.origin + Eigen::Vector3d(0.2, 0, 0), ray.direction};
  const Hit floor = cast_ray(scene, beside, 10);
  EXPECT_EQ(floor.primitive, kGroundPrimitive);
  EXPECT_NEAR(floor.t, 1.0, 1e-9);
}

TEST(RayCastTest, SkippedPrimitiveIsSeenThrough) {
  SceneOptions o;
  o.bottles = 1;
  o.cans = 0;
  o.standing_fraction = 1.0;
  o.pedestrians = o.clutter = 0;
  const Scene scene = make_street_scene(4, o);
  const Primitive* bottle = litter_primitive(scene, 0);
  ASSERT_NE(bottle, nullptr);
  const int index = static_cast<int>(bottle - scene.primitives.data());
  const Ray ray{scene.litter[0].base_world + Eigen::Vector3d(0, 0, 1.0), -Eigen::Vector3d::UnitZ()};
  EXPECT_EQ(cast_ray(scene, ray, 10).primitive, index);
  EXPECT_EQ(cast_ray(scene, ray, 10, {}, false, index).primitive, kGroundPrimitive);
}

}  // namespace
}  // namespace osr::sim
