#include "osr/eval/scan_bench.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>

#include "osr/cloud/psf.hpp"
#include "osr/cloud/rht.hpp"
#include "osr/cloud/scan_measurement.hpp"
#include "osr/core/error.hpp"
#include "osr/core/units.hpp"
#include "osr/synthetic/synthetic_scene.hpp"

namespace osr::eval {

PointGrid scan_bench_cloud(int points) {
  synthetic::SyntheticScene scene;
  scene.planes.push_back({});
  synthetic::SyntheticPlane wall;
  wall.normal = {-1, 0, 0};
  wall.offset = -2.5;
  wall.label = kLabelWall;
  scene.planes.push_back(wall);
  scene.cylinders.push_back(
      synthetic::lying_bottle(scene.planes[0], {0.8, 0.1, 0}, 0.5, 0.035, 0.22));
  scene.cylinders.push_back(
      synthetic::lying_bottle(scene.planes[0], {1.3, -0.4, 0}, -1.0, 0.04, 0.28));
  scene.cylinders.push_back(synthetic::standing_bottle(scene.planes[0], {1.6, 0.5, 0}, 0.033, 0.2));
  synthetic::SyntheticScanOptions scan;
  const int rows = std::max(2, points / (2 * scan.half_width_steps + 1));
  scan.tilt_step = (scan.tilt_max - scan.tilt_min) / (rows - 1);
  std::mt19937_64 rng(42);
  return synthetic::render_synthetic_scan(scene, scan, rng);
}

double floor_f1(const PointGrid& grid, const std::vector<std::size_t>& inliers) {
  std::size_t tp = 0, truth = 0;
  for (std::size_t k : inliers) tp += grid.labels[k] == kLabelFloor;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    truth += grid.points[k].allFinite() && grid.labels[k] == kLabelFloor;
  }
  if (inliers.empty() || truth == 0) return 0.0;
  const double p = static_cast<double>(tp) / inliers.size(), r = static_cast<double>(tp) / truth;
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

std::vector<std::size_t> floor_inliers(const cloud::PlaneSet& planes) {
  for (const auto& p : planes.planes) {
    if (std::abs(p.normal.z()) > std::cos(20 * kDeg)) return p.inliers;
  }
  return {};
}

namespace {

// Issue 15: the 100k cloud without its grid, PSF (k-d tree, its normals and the planes, all
// timed) beside PCL's normals + RANSAC.
void bench_unorganised(BenchReport& report, const FloorBaseline& normals_baseline) {
  const PointGrid row = synthetic::shuffled_row(scan_bench_cloud(100000), 7);
  cloud::ScanMeasurementOptions o;
  o.method = cloud::PlaneMethod::kPsf;
  o.psf.max_planes = 1;
  o.psf.tolerance = kInlierDistance;
  o.psf.viewpoint = synthetic::SyntheticScanOptions{}.kinematics.pivot_in_robot;
  cloud::ScanPlanes planes;
  const double ms = report.time_case("psf_unorganised_100k",
                                     [&] { planes = cloud::find_scan_planes(row, nullptr, o); });
  report.add_figure("psf_unorganised_100k_ns_per_point", ms * 1e6 / row.size());
  report.add_figure("psf_unorganised_100k_floor_f1", floor_f1(row, floor_inliers(planes.planes)));
  report.add_figure("psf_unorganised_100k_normals",
                    static_cast<double>(planes.points_with_normals));
  if (!normals_baseline) return;
  const std::function<std::vector<std::size_t>()> segment = normals_baseline(row, kInlierDistance);
  std::vector<std::size_t> inliers;
  report.time_case("ransac_pcl_unorganised_100k", [&] { inliers = segment(); });
  report.add_figure("ransac_pcl_unorganised_100k_floor_f1", floor_f1(row, inliers));
  report.add_ratio("ransac_pcl_unorganised_100k", "psf_unorganised_100k");
}

}  // namespace

BenchReport bench_scan(int runs, const FloorBaseline& baseline,
                       const FloorBaseline& normals_baseline) {
  OSR_CHECK(runs >= 1, "bench_scan: runs must be >= 1");
  BenchOptions bench_options;
  bench_options.runs = runs;
  BenchReport report("scan", bench_options);
  double valid_20k = 1, valid_400k = 1;
  for (const auto& [label, n] : {std::pair{"20k", 20000}, {"100k", 100000}, {"400k", 400000}}) {
    const PointGrid grid = scan_bench_cloud(n);
    const std::string tag(label);
    const double valid = static_cast<double>(grid.count_valid());
    report.add_figure("valid_points_" + tag, valid);
    if (n == 20000) valid_20k = valid;
    if (n == 400000) valid_400k = valid;
    // Floor removal, as RANSAC's one plane: PSF stops after its first plane, RHT after the
    // first floor-like plane.
    cloud::PsfOptions psf;
    psf.max_planes = 1;
    psf.tolerance = kInlierDistance;
    psf.viewpoint = synthetic::SyntheticScanOptions{}.kinematics.pivot_in_robot;
    cloud::PlaneSet psf_planes;
    const double psf_ms =
        report.time_case("psf_" + tag, [&] { psf_planes = cloud::find_planes_psf(grid, psf); });
    report.add_figure("psf_" + tag + "_ns_per_point", psf_ms * 1e6 / valid);
    report.add_figure("psf_" + tag + "_floor_f1", floor_f1(grid, floor_inliers(psf_planes)));
    cloud::RhtOptions rht;
    rht.floor_only = true;
    rht.tolerance = kInlierDistance;
    rht.viewpoint = psf.viewpoint;
    cloud::PlaneSet rht_planes;
    const double rht_ms = report.time_case("rht_" + tag, [&] {
      std::mt19937_64 rng(1);
      rht_planes = cloud::find_planes_rht(grid, rht, rng);
    });
    report.add_figure("rht_" + tag + "_ns_per_point", rht_ms * 1e6 / valid);
    report.add_figure("rht_" + tag + "_floor_f1", floor_f1(grid, floor_inliers(rht_planes)));
    report.add_figure("rht_" + tag + "_draws", static_cast<double>(rht_planes.draws));
    if (baseline) {
      const std::function<std::vector<std::size_t>()> segment = baseline(grid, kInlierDistance);
      std::vector<std::size_t> ransac_inliers;
      const double ransac_ms =
          report.time_case("ransac_pcl_" + tag, [&] { ransac_inliers = segment(); });
      report.add_figure("ransac_pcl_" + tag + "_ns_per_point", ransac_ms * 1e6 / valid);
      report.add_figure("ransac_pcl_" + tag + "_floor_f1", floor_f1(grid, ransac_inliers));
    }
  }
  if (baseline) {
    report.add_ratio("ransac_pcl_100k", "psf_100k");
    report.add_ratio("ransac_pcl_100k", "rht_100k");
  } else {
    report.add_figure("ransac_pcl_built", 0.0);  // configure with -DOSR_BUILD_PCL_BENCH=ON
  }
  // How time grows with points: 400k/20k holds this many times the points.
  report.add_ratio("psf_400k", "psf_20k");
  report.add_ratio("psf_400k", "psf_100k");
  report.add_ratio("rht_400k", "rht_20k");
  if (baseline) report.add_ratio("ransac_pcl_400k", "ransac_pcl_20k");
  report.add_figure("points_400k/points_20k", valid_400k / valid_20k);
  bench_unorganised(report, normals_baseline);
  return report;
}

}  // namespace osr::eval
