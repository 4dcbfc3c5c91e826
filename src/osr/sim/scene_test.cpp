#include "osr/sim/scene.hpp"

#include <gtest/gtest.h>

#include "osr/core/error.hpp"
#include "osr/core/point_grid.hpp"

namespace osr::sim {
namespace {

TEST(SceneTest, SameSeedSameSceneDifferentSeedsDifferentScenes) {
  const Scene a = make_street_scene(5), b = make_street_scene(5), c = make_street_scene(6);
  ASSERT_EQ(a.litter.size(), b.litter.size());
  for (std::size_t k = 0; k < a.litter.size(); ++k) {
    EXPECT_EQ(a.litter[k].kind, b.litter[k].kind);
    EXPECT_EQ(a.litter[k].base_world, b.litter[k].base_world);
  }
  EXPECT_EQ(a.noise, b.noise);
  EXPECT_NE(a.litter[0].base_world, c.litter[0].base_world);
}

TEST(SceneTest, LitterRestsOnTheGroundWithoutOverlapInsideTheWindow) {
  const SceneOptions o;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Scene s = make_street_scene(seed, o);
    ASSERT_EQ(static_cast<int>(s.litter.size()), o.bottles + o.cans);
    for (std::size_t k = 0; k < s.litter.size(); ++k) {
      const LitterObject& obj = s.litter[k];
      const LitterKind& kind = litter_catalog()[static_cast<std::size_t>(obj.kind)];
      EXPECT_NEAR(obj.axis_world.norm(), 1.0, 1e-12);
      if (obj.standing) {
        EXPECT_NEAR(obj.base_world.z(), 0.0, 1e-12);  // on its base
      } else {
        EXPECT_NEAR(obj.axis_world.z(), 0.0, 1e-12);
        EXPECT_NEAR(obj.centre_world().z(), kind.radius, 1e-12);  // on its body
      }
      const double d = obj.centre_world().head<2>().norm();
      EXPECT_GE(d, o.litter_near_m - kind.length);
      EXPECT_LE(d, o.litter_far_m + kind.length);
      EXPECT_EQ(litter_primitive(s, static_cast<int>(k))->label,
                kLabelObjectBase + static_cast<std::uint32_t>(k));
    }
  }
}

TEST(SceneTest, CatalogHasTwelveBottleKindsAndCans) {
  const auto& c = litter_catalog();
  ASSERT_EQ(static_cast<int>(c.size()), kBottleKinds + kCanKinds);
  for (int k = 0; k < kBottleKinds; ++k)
    EXPECT_EQ(c[static_cast<std::size_t>(k)].cls, LitterClass::kBottle);
  EXPECT_EQ(c[kBottleKinds].cls, LitterClass::kCan);
  for (const auto& kind : c) {
    EXPECT_NEAR(kind.profile.back().x(), kind.length, 1e-12) << kind.name;
    double widest = 0;
    for (std::size_t i = 1; i < kind.profile.size(); ++i) {
      EXPECT_GE(kind.profile[i].x(), kind.profile[i - 1].x()) << kind.name;
      widest = std::max(widest, kind.profile[i].y());
    }
    EXPECT_NEAR(widest, kind.radius, 0.2 * kind.radius) << kind.name;  // neck rings aside
    EXPECT_NEAR(profile_radius(kind, kind.length / 3), kind.radius, 0.15 * kind.radius)
        << kind.name;
  }
}

TEST(SceneTest, PedestriansWalkToAndFroWithinTheirPath) {
  Pedestrian p;
  p.y_min = -2;
  p.y_max = 2;
  p.y0 = 1.5;
  p.speed = 1.0;
  int dir = 0;
  EXPECT_NEAR(p.position(0.25, &dir).y(), 1.75, 1e-12);
  EXPECT_EQ(dir, 1);
  EXPECT_NEAR(p.position(1.0, &dir).y(), 1.5, 1e-12);  // turned at y_max
  EXPECT_EQ(dir, -1);
  for (double t = 0; t < 30; t += 0.37) {
    const double y = p.position(t).y();
    EXPECT_GE(y, p.y_min - 1e-12);
    EXPECT_LE(y, p.y_max + 1e-12);
  }
  Scene s = make_street_scene(9);
  const Eigen::Vector3d before = s.primitives[s.first_dynamic].world_from_local_translation;
  s.set_time(1.0);
  EXPECT_GT((s.primitives[s.first_dynamic].world_from_local_translation - before).norm(), 0.5);
}

TEST(SceneTest, NamedScenesAndBadOptions) {
  for (const auto& name : scene_names()) EXPECT_NO_THROW(make_named_scene(name, 1)) << name;
  EXPECT_THROW(make_named_scene("moon", 1), osr::InvalidOptions);
  EXPECT_EQ(make_named_scene("plane-cylinder", 1).litter.size(), 1u);
  SceneOptions o;
  o.bottles = -1;
  EXPECT_FALSE(o.validate().empty());
  EXPECT_THROW(make_street_scene(1, o), osr::InvalidOptions);
}

}  // namespace
}  // namespace osr::sim
