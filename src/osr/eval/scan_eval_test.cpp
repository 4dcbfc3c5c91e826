#include "osr/eval/scan_eval.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "osr/core/error.hpp"
#include "osr/io/head_config.hpp"

namespace osr::eval {
namespace {

TEST(ScanEvalTest, TruthOfASimulatedSceneFollowsTheRobotPose) {
  const sim::Scene scene = sim::make_street_scene(1);
  geometry::Transform world_from_robot = geometry::Transform::Identity();
  world_from_robot.translate(Eigen::Vector3d(1.0, 0.5, 0.0));
  const eval::ScanTruth t = scan_truth(scene, world_from_robot);
  ASSERT_EQ(t.objects.size(), scene.litter.size());
  EXPECT_NEAR(t.floor_normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(t.floor_offset, 0.0, 1e-12);
  for (std::size_t k = 0; k < t.objects.size(); ++k) {
    const Eigen::Vector3d c = scene.litter[k].centre_world() - Eigen::Vector3d(1.0, 0.5, 0.0);
    EXPECT_LT((t.objects[k].center - c).norm(), 1e-12);
    EXPECT_EQ(t.objects[k].label, kLabelObjectBase + k);
    EXPECT_EQ(t.objects[k].standing, scene.litter[k].standing);
  }
}

// The goal on the simulator's scans (clear and tinted PET bottles with shoulders and
// necks, cans, lying and standing, URG noise, black spots, mixed returns): every object seen
// well (0.5–1.5 m, ≥ 100 points) of two street scenes is found, its pose right, its centre
// within 15 mm and its axis within 5°; their medians within 10 mm and 3°. A centroid instead of
// a cylinder fit errs by about half a radius (15–25 mm); a fit over shoulder and neck turns a
// 1.5 l bottle's axis by 10°.
TEST(ScanEvalTest, WellSeenObjectsOfSimulatedStreetScenesHaveTheirTruePosture) {
  const geometry::HeadGeometry head = io::default_head_geometry();
  std::vector<double> centre_mm, axis_deg;
  int standing = 0, lying = 0;
  for (std::uint64_t seed : {3u, 4u}) {
    const SimulatedScanCase c = simulated_scan_case(seed, head);
    cloud::ScanMeasurementOptions options;
    options.psf.viewpoint = c.viewpoint;
    const cloud::ScanMeasurement m = cloud::measure_scan(c.grid, options);
    ASSERT_TRUE(m.floor.has_value()) << seed;
    const eval::SceneScore s = eval::score_scan(c.truth, c.grid, m);
    EXPECT_LT(s.floor_angle_error_deg, 0.5) << seed;
    for (std::size_t k = 0; k < s.bottles.size(); ++k) {
      const eval::BottleScore& b = s.bottles[k];
      if (b.distance < 0.5 || b.distance > 1.5 || b.points < 100) continue;
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " object " << k);
      ASSERT_TRUE(b.detected);
      EXPECT_TRUE(b.pose_correct);
      EXPECT_LT(b.center_error, 0.015);
      EXPECT_LT(b.axis_error_deg, 5.0);
      centre_mm.push_back(b.center_error * 1000);
      axis_deg.push_back(b.axis_error_deg);
      (b.truly_standing ? standing : lying)++;
    }
  }
  ASSERT_GE(lying, 4);
  ASSERT_GE(standing, 1);
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  EXPECT_LT(median(centre_mm), 10.0);
  EXPECT_LT(median(axis_deg), 3.0);
}

// The shop fronts (y = 2.8 m in Σw = Σr here, 3–5 m from the LRF, where its σ reaches
// 15–20 mm) are a plane PSF and RHT must find beside the floor: with 40 mm normal spans and
// 0.5 m triples neither did.
TEST(ScanEvalTest, ShopFrontOfASimulatedStreetIsFoundByPsfAndRht) {
  const geometry::HeadGeometry head = io::default_head_geometry();
  const SimulatedScanCase c = simulated_scan_case(3, head);
  const double wall_y = sim::SceneOptions{}.wall_left_y;
  for (const cloud::PlaneMethod method : {cloud::PlaneMethod::kPsf, cloud::PlaneMethod::kRht}) {
    cloud::ScanMeasurementOptions options;
    options.method = method;
    options.psf.viewpoint = options.rht.viewpoint = c.viewpoint;
    const cloud::ScanMeasurement m = cloud::measure_scan(c.grid, options);
    int walls = 0;
    for (const cloud::Plane& p : m.planes.planes) {
      if (std::abs(p.normal.y()) < std::cos(2.0 * M_PI / 180)) continue;
      ++walls;
      EXPECT_NEAR(std::abs(p.offset), wall_y, 0.02);
      EXPECT_GT(p.inliers.size(), 2000u);
    }
    EXPECT_EQ(walls, 1) << (method == cloud::PlaneMethod::kPsf ? "psf" : "rht");
  }
}

TEST(ScanEvalTest, ReportCountsOnlyObjectsThatShouldBeDetected) {
  const geometry::HeadGeometry head = io::default_head_geometry();
  ScanEvalOptions o;
  o.scenes = 2;
  const nlohmann::json r = to_json(evaluate_scans(o, head));
  EXPECT_EQ(r["source"], "sim");
  // Every litter object is either scored or said why not.
  std::size_t litter = 0;
  for (std::uint64_t seed : {1u, 2u}) litter += sim::make_street_scene(seed).litter.size();
  EXPECT_EQ(r["objects"].get<std::size_t>() + r["not_scored_out_of_range"].get<std::size_t>() +
                r["not_scored_too_few_points"].get<std::size_t>(),
            litter);
  EXPECT_EQ(r["by_distance"]["0.5-1.25m"]["objects"].get<std::size_t>() +
                r["by_distance"]["1.25-2m"]["objects"].get<std::size_t>(),
            r["objects"].get<std::size_t>());
  EXPECT_TRUE(r["by_class"].contains("bottle"));
  EXPECT_GT(r["floor_precision"].get<double>(), 0.9);
  EXPECT_GT(r["floor_recall"].get<double>(), 0.95);
  EXPECT_GT(r["detection_rate"].get<double>(), 0.8);

  o.source = ScanSource::kSynthetic;
  o.scenes = 3;
  const nlohmann::json s = to_json(evaluate_scans(o, head));
  EXPECT_EQ(s["source"], "synthetic");
  EXPECT_FALSE(s.contains("not_scored_out_of_range"));
  EXPECT_GT(s["detection_rate"].get<double>(), 0.9);

  o.scenes = 0;
  EXPECT_THROW(evaluate_scans(o, head), InvalidOptions);
}

}  // namespace
}  // namespace osr::eval
