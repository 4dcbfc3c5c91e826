#include "osr/urg_emulator/simulated_scene_source.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace osr::urg_emulator {
namespace {

TEST(SimulatedSceneSourceTest, PlaneAndCylinderSceneGivesTheFloorWhenTilted) {
  // The §5.4.3 check scene, the head tilted 30° nose down, the noise-free model: the forward
  // beam meets the floor 0.40 m below the pivot at 0.40 / sin 30° = 0.80 m.
  geometry::HeadKinematics head;
  head.pivot_in_robot = {0.0, 0.0, 0.40};
  const double tilt = 30.0 * M_PI / 180.0;
  SimulatedSceneSource source(sim::make_named_scene("plane-cylinder", 1), head, {0.0, tilt, 0.0},
                              sim::UrgErrorModel::noise_free());
  const UrgParameters urg;
  std::vector<std::uint16_t> a, b;
  source.measure(urg, 0, 0.0, a);
  source.measure(urg, 0, 0.0, b);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(kLastStep + 1));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a[0], 19);
  const double expected_mm = 400.0 / std::sin(tilt);
  // Unless the cylinder stands in front: then it is nearer.
  EXPECT_LE(a[static_cast<std::size_t>(urg.front_step)], expected_mm + 1.0);
  EXPECT_GT(a[static_cast<std::size_t>(urg.front_step)], 20);
  int floor_hits = 0;
  for (int s = urg.first_step; s <= urg.last_step; ++s) {
    const double theta = urg.step_angle(s);
    // The floor along a beam at angle θ in the tilted scan plane: 0.40 / (sin β cos θ).
    if (std::cos(theta) < 0.3) continue;
    const double floor_mm = 400.0 / (std::sin(tilt) * std::cos(theta));
    if (std::abs(a[static_cast<std::size_t>(s)] - floor_mm) <= 1.0) ++floor_hits;
  }
  EXPECT_GT(floor_hits, 300);
}

}  // namespace
}  // namespace osr::urg_emulator
