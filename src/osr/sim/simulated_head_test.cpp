#include "osr/sim/simulated_head.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "osr/core/error.hpp"
#include "osr/sim/sim_test_util.hpp"

namespace osr::sim {
namespace {

TEST(MotorDynamicsTest, TriangularAndTrapezoidalMoveTimes) {
  MotorDynamics m;
  m.max_speed = 1.0;
  m.max_acceleration = 4.0;
  EXPECT_DOUBLE_EQ(m.move_time(0.0), 0.0);
  // Short move: never reaches full speed, t = 2·sqrt(d/a).
  EXPECT_NEAR(m.move_time(0.1), 2 * std::sqrt(0.1 / 4.0), 1e-12);
  // Long move: d/v + v/a.
  EXPECT_NEAR(m.move_time(2.0), 2.0 + 0.25, 1e-12);
  EXPECT_NEAR(m.move_time(-2.0), 2.25, 1e-12);
}

TEST(SimulatedHeadTest, MovesInWholePulsesTakingSimulatedTime) {
  const geometry::HeadGeometry geo = io::default_head_geometry();
  SimulatedHeadOptions o;
  SimulatedHead head(testing::still_scene(51), geo, {}, o);
  EXPECT_EQ(head.now(), head::Duration(0));
  const geometry::MotorAngles target{0.3, 0.2001, -0.1};
  const auto took = head.move_to(target);
  ASSERT_TRUE(took);
  const geometry::MotorAngles a = head.angles();
  const double pulse = geo.kinematics.tilt.radians_per_pulse();
  EXPECT_NEAR(a.beta, target.beta, pulse / 2 + 1e-12);
  EXPECT_DOUBLE_EQ(a.beta, geo.kinematics.tilt.angle_from_pulses(head.pulses().tilt));
  const double expected = o.pan.move_time(a.alpha) + o.settle_s;  // pan has the longest way
  EXPECT_NEAR(head::to_seconds(*took), expected, 1e-6);
  EXPECT_EQ(head.now(), *took);
  // Beyond the tilt limit (75°): no motion, no time.
  EXPECT_FALSE(head.move_to({0.0, 1.5, 0.0}));
  EXPECT_EQ(head.now(), *took);
  head.wait(std::chrono::milliseconds(250));
  EXPECT_NEAR(head::to_seconds(head.now()), expected + 0.25, 1e-6);
}

TEST(SimulatedHeadTest, GrabAdvancesTheClockAndIsDeterministic) {
  const geometry::HeadGeometry geo = io::default_head_geometry();
  SimulatedHead a(make_street_scene(52), geo), b(make_street_scene(52), geo);
  ASSERT_TRUE(a.move_to({0, 0.4, 0}));
  ASSERT_TRUE(b.move_to({0, 0.4, 0}));
  const head::StereoFrame fa = a.grab_stereo(), fb = b.grab_stereo();
  EXPECT_EQ(fa.time, fb.time);
  EXPECT_EQ(cv::norm(fa.left, fb.left, cv::NORM_INF), 0.0);
  EXPECT_NEAR(head::to_seconds(a.now() - fa.time), a.options().frame_period_s, 1e-9);
  // The next frame: pedestrians have moved, sensor noise differs.
  const head::StereoFrame fa2 = a.grab_stereo();
  EXPECT_GT(cv::norm(fa.left, fa2.left, cv::NORM_L1), 0.0);
}

TEST(SimulatedHeadTest, TiltScanThroughTheInterfaceSweepsBetaLineByLine) {
  SimulatedHead head(testing::still_scene(53), io::default_head_geometry());
  head::TiltSweep sweep{0.1, 0.5, 9};
  head::SensorHead& iface = head;
  const lrf::RawTiltScan raw = head::tilt_scan(iface, sweep);
  ASSERT_EQ(raw.lines.size(), 9u);
  EXPECT_EQ(raw.steps(), 682);
  const double pulse = head.geometry().kinematics.tilt.radians_per_pulse();
  for (std::size_t j = 0; j < raw.lines.size(); ++j) {
    EXPECT_NEAR(raw.lines[j].tilt_start, 0.1 + 0.05 * static_cast<double>(j), pulse);
    if (j > 0) {
      EXPECT_GE(raw.lines[j].time_s - raw.lines[j - 1].time_s, 0.1);
    }
  }
  EXPECT_THROW(head::tilt_scan(iface, {0.0, 2.0, 5}), osr::InvalidOptions);
  EXPECT_THROW(head::tilt_scan(iface, {0.0, 0.5, 1}), osr::InvalidOptions);
}

TEST(SimulatedHeadTest, SameSeedSameScanDifferentSeedDifferentNoise) {
  auto scan = [](std::uint64_t seed) {
    SimulatedHeadOptions o;
    o.seed = seed;
    SimulatedHead head(testing::still_scene(54), io::default_head_geometry(), {}, o);
    return simulate_tilt_scan(head, {0.2, 0.4, 5}).raw;
  };
  const lrf::RawTiltScan a = scan(1), b = scan(1), c = scan(2);
  for (std::size_t j = 0; j < a.lines.size(); ++j)
    EXPECT_EQ(a.lines[j].ranges_mm, b.lines[j].ranges_mm);
  EXPECT_NE(a.lines[0].ranges_mm, c.lines[0].ranges_mm);
}

}  // namespace
}  // namespace osr::sim
