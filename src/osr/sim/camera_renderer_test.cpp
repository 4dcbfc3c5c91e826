#include "osr/sim/camera_renderer.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "osr/geometry/head_geometry.hpp"
#include "osr/io/pcd.hpp"
#include "osr/sim/ray_cast.hpp"
#include "osr/sim/sim_test_util.hpp"
#include "osr/sim/simulated_head.hpp"
#include "osr/sim/truth.hpp"

namespace osr::sim {
namespace {

constexpr double kBoxSlack = 1.0;  // px: the box is sampled on the surface, pixels are centres

TEST(CameraRendererTest, EveryRenderedObjectPixelFallsInsideItsTruthBox) {
  geometry::HeadGeometry head = io::default_head_geometry();
  for (std::uint64_t seed : {31u, 32u, 33u}) {
    if (seed == 33u) {  // a real lens: barrel distortion, off-centre principal point
      for (auto* in : {&head.left_intrinsics, &head.right_intrinsics}) {
        in->distortion.k1 = -0.25;
        in->distortion.k2 = 0.08;
        in->distortion.p1 = 0.001;
        in->cx = 331.0;
      }
    }
    const Scene scene = make_street_scene(seed);
    const geometry::MotorAngles angles{0.0, testing::kImageTilt, 0.0};
    const StereoImages images =
        render_stereo(scene, head, geometry::Transform::Identity(), angles, {}, seed);
    const SceneTruth truth =
        compute_truth(scene, head, angles, geometry::Transform::Identity(), images);
    int checked = 0;
    for (const ObjectTruth& o : truth.objects) {
      const int prim = static_cast<int>(litter_primitive(scene, o.index) - scene.primitives.data());
      for (const auto& [ids, box] : {std::pair{&images.left.primitive, o.box_left},
                                     std::pair{&images.right.primitive, o.box_right}}) {
        int pixels = 0;
        for (int v = 0; v < ids->rows; ++v)
          for (int u = 0; u < ids->cols; ++u) {
            if (ids->at<int>(v, u) != prim) continue;
            ++pixels;
            ASSERT_TRUE(box.has_value()) << "object " << o.index << " is seen but has no box";
            EXPECT_GE(u, (*box)[0] - kBoxSlack);
            EXPECT_LE(u, (*box)[0] + (*box)[2] + kBoxSlack);
            EXPECT_GE(v, (*box)[1] - kBoxSlack);
            EXPECT_LE(v, (*box)[1] + (*box)[3] + kBoxSlack);
          }
        if (pixels == 0) {
          EXPECT_FALSE(box.has_value());
        }
        checked += pixels > 0 ? 1 : 0;
      }
    }
    EXPECT_GE(checked, 6) << "most objects are in view";
  }
}

// The renderer and the geometry module agree: an LRF point of object k in scan.pcd, projected
// with locate_robot_point (Eq. 4, 8–10), lands on object k's pixels of the left image.
TEST(CameraRendererTest, ScanPointsOfAnObjectProjectOntoItsPixelsInTheLeftImage) {
  for (bool distorted : {false, true}) {
    geometry::HeadGeometry head = io::default_head_geometry();
    if (distorted) {
      head.left_intrinsics.distortion.k1 = -0.25;
      head.left_intrinsics.distortion.k2 = 0.08;
    }
    SimulatedHeadOptions o;
    o.urg_model = UrgErrorModel::noise_free();
    SimulatedHead sim(testing::still_scene(33), head, {}, o);
    const geometry::MotorAngles angles{0.0, testing::kImageTilt, 0.0};
    ASSERT_TRUE(sim.move_to(angles));
    (void)sim.grab_stereo();
    const cv::Mat ids = sim.last_render().left.primitive.clone();
    const geometry::MotorAngles image_angles = sim.angles();
    const SimulatedTiltScan scan = simulate_tilt_scan(sim, {});
    const std::string path = std::string(::testing::TempDir()) + "sim_projection_scan.pcd";
    io::write_pcd(path, scan.grid);
    const PointGrid grid = io::read_pcd(path);
    std::filesystem::remove(path);
    ASSERT_TRUE(grid.has_labels());
    int inside = 0, on_object = 0;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const std::uint32_t label = grid.labels[i];
      if (!grid.points[i].allFinite() || label < kLabelObjectBase) continue;
      const geometry::HeadPoint hp =
          geometry::locate_robot_point(head, image_angles, grid.points[i].cast<double>());
      if (!hp.left.ok()) continue;
      ++inside;
      const int u = static_cast<int>(std::lround(hp.left.pixel.x()));
      const int v = static_cast<int>(std::lround(hp.left.pixel.y()));
      const int prim = ids.at<int>(v, u);
      if (prim >= 0 && sim.scene().primitives[static_cast<std::size_t>(prim)].label == label)
        ++on_object;
    }
    ASSERT_GT(inside, 300);
    // The LRF sits 6 cm from the left camera, so a few points are hidden from it by another
    // object, and points on an outline may round onto the neighbour pixel.
    EXPECT_GT(static_cast<double>(on_object) / inside, 0.9) << (distorted ? "distorted" : "ideal");
  }
}

TEST(CameraRendererTest, SameSeedSameBytesDifferentSeedsDifferentImages) {
  const geometry::HeadGeometry head = io::default_head_geometry();
  const geometry::MotorAngles angles{0.0, testing::kImageTilt, 0.0};
  auto render = [&](std::uint64_t seed) {
    return render_stereo(make_street_scene(seed), head, geometry::Transform::Identity(), angles, {},
                         seed);
  };
  const StereoImages a = render(41), b = render(41), c = render(42);
  auto same = [](const cv::Mat& x, const cv::Mat& y) {
    return x.size() == y.size() && x.type() == y.type() &&
           std::equal(x.datastart, x.dataend, y.datastart);
  };
  EXPECT_TRUE(same(a.left.bgr, b.left.bgr));
  EXPECT_TRUE(same(a.right.bgr, b.right.bgr));
  EXPECT_FALSE(same(a.left.bgr, c.left.bgr));
  EXPECT_EQ(a.left.bgr.type(), CV_8UC3);
  EXPECT_EQ(a.left.bgr.cols, 640);
  EXPECT_EQ(a.left.bgr.rows, 480);
  // One thread or two: the same bytes.
  CameraOptions one;
  one.threads = 1;
  const StereoImages d =
      render_stereo(make_street_scene(41), head, geometry::Transform::Identity(), angles, one, 41);
  EXPECT_TRUE(same(a.left.bgr, d.left.bgr));
}

TEST(CameraRendererTest, SunSaturatesBrightSurfacesAndShadowsAreDarker) {
  const geometry::HeadGeometry head = io::default_head_geometry();
  SceneOptions o;
  o.light = Light::kSunny;
  const Scene scene = make_street_scene(43, o);
  const geometry::MotorAngles angles{0.0, testing::kImageTilt, 0.0};
  CameraOptions shadows, none;
  none.shadows = false;
  const StereoImages a =
      render_stereo(scene, head, geometry::Transform::Identity(), angles, shadows, 1);
  const StereoImages b =
      render_stereo(scene, head, geometry::Transform::Identity(), angles, none, 1);
  int saturated = 0, shadowed = 0, ground = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const cv::Vec3b p = a.left.bgr.at<cv::Vec3b>(v, u), q = b.left.bgr.at<cv::Vec3b>(v, u);
      saturated += (p[0] == 255 || p[1] == 255 || p[2] == 255) ? 1 : 0;
      if (a.left.primitive.at<int>(v, u) != kGroundPrimitive) continue;
      ++ground;
      shadowed += (q[1] - p[1] > 40) ? 1 : 0;
    }
  EXPECT_GT(saturated, 50) << "sunlit white surfaces exceed the dynamic range";
  EXPECT_GT(shadowed, 200) << "objects cast hard shadows on the ground";
  EXPECT_GT(ground, 100000);
}

}  // namespace
}  // namespace osr::sim
