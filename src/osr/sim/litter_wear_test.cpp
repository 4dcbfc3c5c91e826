#include "osr/sim/litter_wear.hpp"

#include <gtest/gtest.h>

#include <random>

#include "osr/sim/ray_cast.hpp"
#include "osr/sim/scene.hpp"

namespace osr::sim {
namespace {

TEST(LitterWearTest, SquashAndUnsquashAreInverseAndKeepTheAxis) {
  LitterWear w;
  w.crush = 0.4;
  w.crush_direction = Eigen::Vector2d(1, 1).normalized();
  const Eigen::Vector3d p(0.03, -0.01, 0.12);
  EXPECT_LT((w.unsquash(w.squash(p)) - p).norm(), 1e-15);
  // Along the crush direction the width shrinks to 40 %; across it, nothing changes.
  const Eigen::Vector3d along(0.02, 0.02, 0.05), across(0.02, -0.02, 0.05);
  EXPECT_NEAR(w.squash(along).head<2>().norm(), 0.4 * along.head<2>().norm(), 1e-15);
  EXPECT_LT((w.squash(across) - across).norm(), 1e-15);
}

// Wear comes from a stream of its own: the worn street is the plain street with its litter
// worn (same kinds, places, light, pedestrians), and a crushed lying object still lies on the
// ground.
TEST(LitterWearTest, WornStreetIsThePlainStreetWithItsLitterWorn) {
  for (std::uint64_t seed : {3u, 8u, 21u}) {
    const Scene plain = make_street_scene(seed);
    SceneOptions o;
    o.worn_share = 1.0;
    const Scene worn = make_street_scene(seed, o);
    ASSERT_EQ(worn.litter.size(), plain.litter.size());
    ASSERT_EQ(worn.primitives.size(), plain.primitives.size());
    EXPECT_EQ(worn.ground, plain.ground);
    EXPECT_EQ(worn.lighting.to_sun, plain.lighting.to_sun);
    int crushed = 0;
    for (std::size_t i = 0; i < worn.litter.size(); ++i) {
      const LitterObject &a = plain.litter[i], &b = worn.litter[i];
      EXPECT_TRUE(a.wear.plain());
      EXPECT_FALSE(b.wear.plain()) << "seed " << seed << " object " << i;
      EXPECT_EQ(a.kind, b.kind);
      EXPECT_EQ(a.standing, b.standing);
      EXPECT_NEAR((a.base_world - b.base_world).head<2>().norm(), 0.0, 1e-12);
      const double r = litter_catalog()[static_cast<std::size_t>(b.kind)].radius;
      EXPECT_NEAR(b.base_world.z(), b.standing ? 0.0 : r * b.wear.crush, 1e-12);
      crushed += b.wear.crush < 1;
    }
    EXPECT_GT(crushed, 0) << "seed " << seed;
  }
}

TEST(LitterWearTest, RoughGroundsComeOnlyWhenAskedAndKeepTheLayout) {
  int rough = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Scene plain = make_street_scene(seed);
    EXPECT_TRUE(plain.ground == Ground::kTiles || plain.ground == Ground::kAsphalt);
    SceneOptions o;
    o.rough_ground = true;
    const Scene s = make_street_scene(seed, o);
    rough += s.ground == Ground::kSoil || s.ground == Ground::kGravel;
    ASSERT_EQ(s.litter.size(), plain.litter.size());
    for (std::size_t i = 0; i < s.litter.size(); ++i)
      EXPECT_EQ(s.litter[i].base_world, plain.litter[i].base_world);
  }
  EXPECT_GT(rough, 15);  // half of them, by the seed
  EXPECT_LT(rough, 45);
}

// One litter object of `kind`, standing or lying along +x, on an empty floor.
Scene one_object(int kind, bool standing, const LitterWear& wear) {
  SceneOptions o;
  o.bottles = kind < kBottleKinds ? 1 : 0;
  o.cans = 1 - o.bottles;
  o.pedestrians = o.clutter = 0;
  o.standing_fraction = standing ? 1.0 : 0.0;
  Scene s = make_street_scene(2, o);
  LitterObject& obj = s.litter.at(0);
  obj.kind = kind;
  obj.roll = 0;
  const LitterKind& k = litter_catalog()[static_cast<std::size_t>(kind)];
  if (standing) {
    obj.axis_world = Eigen::Vector3d::UnitZ();
    obj.base_world = {1.0, 0.0, 0.0};
  } else {
    obj.axis_world = Eigen::Vector3d::UnitX();
    obj.base_world = {1.0 - k.length / 2, 0.0, k.radius * wear.crush};
  }
  obj.wear = wear;
  for (Primitive& p : s.primitives)
    if (p.shape == Shape::kRevolution) {
      p.kind = kind;
      // Local x is the world's up for a lying object along +x (frame_with_z's choice).
      Eigen::Matrix3d r;
      r.col(2) = obj.axis_world;
      r.col(0) = standing ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
      r.col(1) = r.col(2).cross(r.col(0));
      p.world_from_local_rotation = r;
      p.world_from_local_translation = obj.base_world;
      p.update_bound();
    }
  return s;
}

TEST(LitterWearTest, ACrushedLyingBottleIsFlatterAndItsHitsLieOnItsSurface) {
  const int kind = 0;
  const LitterKind& k = litter_catalog()[kind];
  LitterWear w;
  w.crush = 0.5;
  w.crush_direction = Eigen::Vector2d::UnitX();  // the local x that points up
  const Scene s = one_object(kind, false, w);
  const double z_mid = k.length / 2;
  const Ray down{{1.0, 0.0, 1.0}, -Eigen::Vector3d::UnitZ()};
  const Hit hit = cast_ray(s, down, 10);
  ASSERT_TRUE(hit.hit());
  ASSERT_GE(hit.primitive, 0);
  // Axis at r·c above the ground, the top a further profile radius × c above it.
  EXPECT_NEAR(1.0 - hit.t, k.radius * 0.5 + profile_radius(k, z_mid) * 0.5, 1e-9);
  EXPECT_NEAR(hit.normal.z(), 1.0, 1e-9);
  // Seen from the side (along y) the body keeps its full width.
  const Ray side{{1.0, -1.0, k.radius * 0.5}, Eigen::Vector3d::UnitY()};
  const Hit from_side = cast_ray(s, side, 10);
  ASSERT_GE(from_side.primitive, 0);
  EXPECT_NEAR(1.0 - from_side.t, profile_radius(k, z_mid), 1e-9);
  // Random rays: every hit on the worn body lies on it.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  int on_body = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d origin(1.0 + 0.6 * u(rng), 0.6 * u(rng), 0.3 + 0.2 * u(rng));
    const Eigen::Vector3d aim(1.0 + 0.12 * u(rng), 0.05 * u(rng), 0.03 + 0.03 * u(rng));
    const Ray ray{origin, (aim - origin).normalized()};
    const Hit h = cast_ray(s, ray, 10);
    if (h.primitive < 0) continue;
    ++on_body;
    ASSERT_LT(surface_distance(s, h.primitive, origin + h.t * ray.direction), 1e-7) << i;
  }
  EXPECT_GT(on_body, 500);
}

TEST(LitterWearTest, ALostCapOpensTheNeck) {
  const int kind = 0;
  const LitterKind& k = litter_catalog()[kind];
  LitterWear w;
  const Ray down{{1.0, 0.0, 1.0}, -Eigen::Vector3d::UnitZ()};
  const Hit capped = cast_ray(one_object(kind, true, w), down, 10);
  ASSERT_GE(capped.primitive, 0);
  EXPECT_NEAR(1.0 - capped.t, k.length, 1e-9);  // the cap's top
  w.cap_off = true;
  const Hit open = cast_ray(one_object(kind, true, w), down, 10);
  ASSERT_TRUE(open.hit());
  EXPECT_NEAR(1.0 - open.t, 0.0, 1e-9);  // down the open neck onto the bottom (on the ground)
}

TEST(LitterWearTest, BadShareIsRefused) {
  SceneOptions o;
  o.worn_share = 1.5;
  EXPECT_FALSE(o.validate().empty());
  o.worn_share = -0.1;
  EXPECT_FALSE(o.validate().empty());
}

}  // namespace
}  // namespace osr::sim
