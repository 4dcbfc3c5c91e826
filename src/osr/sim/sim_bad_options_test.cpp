// Every public entry point of `sim` (and head::tilt_scan, which has no test target of its own)
// that takes options: bad options are an osr::InvalidOptions naming the function, never a
// crash or a std::invalid_argument (docs/errors.md).

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "osr/core/error.hpp"
#include "osr/core/error_test_util.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/head/sensor_head.hpp"
#include "osr/sim/camera_renderer.hpp"
#include "osr/sim/lrf_simulator.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/sequence.hpp"
#include "osr/sim/simulated_head.hpp"
#include "osr/sim/templates.hpp"
#include "osr/sim/truth.hpp"

namespace osr::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(SimBadOptionsTest, CameraRendererWithBadOptionsIsInvalidOptions) {
  const geometry::HeadGeometry head;
  CameraOptions o;
  o.gamma = 0;
  const std::string why = invalid_options_message([&] { CameraRenderer(head.left_intrinsics, o); });
  EXPECT_EQ(why, "CameraRenderer: gamma must be > 0");
  o = {};
  o.threads = 0;
  EXPECT_THROW(StereoRenderer(head, o), InvalidOptions);
  o = {};
  o.blur_sigma = kNaN;
  EXPECT_THROW(
      render_stereo(make_named_scene("empty", 1), head, geometry::Transform::Identity(), {}, o, 1),
      InvalidOptions);
  geometry::CameraIntrinsics bad;
  bad.width = 0;
  EXPECT_THROW(CameraRenderer(bad, CameraOptions{}), InvalidOptions);
}

TEST(SimBadOptionsTest, LrfSimulatorWithABadErrorModelIsInvalidOptions) {
  Scene scene = make_named_scene("empty", 1);
  const geometry::HeadKinematics kinematics;
  std::mt19937_64 rng(1);
  UrgErrorModel model;
  model.edge_jump_m = 0;
  EXPECT_THROW(simulate_scan_line(scene, kinematics, UrgParameters{}, model, ScanPose{}, rng),
               InvalidOptions);
  model = {};
  model.mixed_pixel_probability = kNaN;
  EXPECT_THROW(simulate_scan_line(scene, kinematics, UrgParameters{}, model, ScanPose{}, rng),
               InvalidOptions);
  UrgParameters urg;
  urg.scan_rpm = 0;
  EXPECT_THROW(simulate_scan_line(scene, kinematics, urg, UrgErrorModel{}, ScanPose{}, rng),
               InvalidOptions);
  geometry::HeadKinematics bad_kinematics;
  bad_kinematics.pan.direction = 0;
  EXPECT_THROW(
      simulate_scan_line(scene, bad_kinematics, UrgParameters{}, UrgErrorModel{}, ScanPose{}, rng),
      InvalidOptions);
}

TEST(SimBadOptionsTest, SceneWithBadOptionsOrAnUnknownNameIsInvalidOptions) {
  SceneOptions o;
  o.bottles = -1;
  EXPECT_THROW(make_street_scene(1, o), InvalidOptions);
  o = {};
  o.litter_far_m = kNaN;
  EXPECT_THROW(make_street_scene(1, o), InvalidOptions);
  const std::string why = invalid_options_message([] { make_named_scene("moon", 1); });
  EXPECT_NE(why.find("unknown scene 'moon'"), std::string::npos) << why;
}

TEST(SimBadOptionsTest, TemplatesWithBadOptionsAreInvalidOptions) {
  TemplateOptions o;
  o.rotation_step_deg = 0;
  EXPECT_THROW(render_templates(o), InvalidOptions);
  o = {};
  o.depressions_deg = {};
  EXPECT_THROW(render_templates(o), InvalidOptions);
}

TEST(SimBadOptionsTest, SimulatedHeadWithBadOptionsIsInvalidOptionsBeforeRendering) {
  const geometry::HeadGeometry head;
  SimulatedHeadOptions o;
  o.frame_period_s = 0;
  EXPECT_THROW(SimulatedHead(make_named_scene("empty", 1), head, {}, o), InvalidOptions);
  o = {};
  o.camera.gamma = kNaN;
  EXPECT_THROW(SimulatedHead(make_named_scene("empty", 1), head, {}, o), InvalidOptions);
  UrgParameters urg;
  urg.max_range_mm = 1;
  EXPECT_THROW(SimulatedHead(make_named_scene("empty", 1), head, urg), InvalidOptions);
  geometry::HeadGeometry bad = head;
  bad.left_intrinsics.height = 0;
  const std::string why =
      invalid_options_message([&] { SimulatedHead(make_named_scene("empty", 1), bad); });
  EXPECT_EQ(why.rfind("SimulatedHead: geometry: ", 0), 0u) << why;
}

TEST(SimBadOptionsTest, SequenceWithBadOptionsOrAnglesIsInvalidOptions) {
  const geometry::HeadGeometry head;
  const auto ignore = [](const SequenceFrame&) {};
  SequenceOptions o;
  o.frames = 0;
  EXPECT_THROW(run_sequence(make_named_scene("empty", 1), head, o, 1, ignore), InvalidOptions);
  o = {};
  o.frames = 1;
  o.angles.beta = 10.0;  // rad: far beyond the tilt motor
  EXPECT_THROW(run_sequence(make_named_scene("empty", 1), head, o, 1, ignore), InvalidOptions);
}

TEST(SimBadOptionsTest, TiltScanWithABadSweepIsInvalidOptions) {
  SimulatedHead sim(make_named_scene("empty", 1), geometry::HeadGeometry{});
  head::SensorHead& head = sim;
  EXPECT_THROW(head::tilt_scan(head, {0.1, 0.1, 5}), InvalidOptions);
  EXPECT_THROW(head::tilt_scan(head, {0.0, kNaN, 5}), InvalidOptions);
  EXPECT_THROW(head::tilt_scan(head, {0.0, 0.5, 1}), InvalidOptions);
  EXPECT_THROW(head::tilt_scan(head, {0.0, 10.0, 3}), InvalidOptions);  // beyond the motor
}

TEST(SimBadOptionsTest, TruthOfABadHeadIsInvalidOptions) {
  geometry::HeadGeometry head;
  head.right_intrinsics.focal_length = 0;
  EXPECT_THROW(compute_truth(make_named_scene("empty", 1), head, {},
                             geometry::Transform::Identity(), StereoImages{}),
               InvalidOptions);
}

}  // namespace
}  // namespace osr::sim
