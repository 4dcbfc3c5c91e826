// osr bench scan: PSF and RHT floor extraction at 20k, 100k and 400k points, beside PCL's
// RANSAC plane segmentation (when built with -DOSR_BUILD_PCL_BENCH=ON), with floor-inlier F1
// against the synthetic scene's truth labels. Every case times the whole plane extraction from
// the grid's points: PSF's and RHT's normals included (RANSAC needs none); only PCL's copy of
// the points into its own cloud type is made beforehand. All three take the points within
// the same 10 mm of their plane as inliers.

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "commands.hpp"
#include "osr/cloud/psf.hpp"
#include "osr/cloud/rht.hpp"
#include "osr/eval/bench_report.hpp"
#include "osr/synthetic/synthetic_scene.hpp"
#ifdef OSR_HAVE_PCL
#include "pcl_ransac.hpp"
#endif

namespace osr::tools {
namespace {

struct BenchScanOptions {
  bool json = false;
  int runs = 21;  // sub-millisecond cases: more runs keep the median steady
};

// A street scene: floor, a wall 2.5 m ahead, three bottles; `points` grid points (485 beams ×
// rows, the tilt step shrunk to fit).
PointGrid bench_cloud(int points) {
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

// F1 of `inliers` against the points labelled floor.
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

// The inliers of the first plane within 20° of z (the floor), or none.
std::vector<std::size_t> floor_inliers(const cloud::PlaneSet& planes) {
  for (const auto& p : planes.planes) {
    if (std::abs(p.normal.z()) > std::cos(20 * M_PI / 180)) return p.inliers;
  }
  return {};
}

constexpr double kInlierDistance = 0.010;  // m: RANSAC's distance threshold, for all three

constexpr const char* kNote =
    "times: the whole plane extraction from the grid points; PSF and RHT include their local "
    "normals (RANSAC uses none); all methods: inliers within 10 mm of the plane";

void run(const BenchScanOptions& o) {
  eval::BenchOptions bench_options;
  bench_options.runs = o.runs;
  eval::BenchReport report("scan", bench_options);
  double valid_20k = 1, valid_400k = 1;
  for (const auto& [label, n] : {std::pair{"20k", 20000}, {"100k", 100000}, {"400k", 400000}}) {
    const PointGrid grid = bench_cloud(n);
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
#ifdef OSR_HAVE_PCL
    const PclRansacBaseline ransac(grid);
    std::vector<std::size_t> ransac_inliers;
    const double ransac_ms = report.time_case(
        "ransac_pcl_" + tag, [&] { ransac_inliers = ransac.segment(kInlierDistance); });
    report.add_figure("ransac_pcl_" + tag + "_ns_per_point", ransac_ms * 1e6 / valid);
    report.add_figure("ransac_pcl_" + tag + "_floor_f1", floor_f1(grid, ransac_inliers));
#endif
  }
#ifdef OSR_HAVE_PCL
  report.add_ratio("ransac_pcl_100k", "psf_100k");
  report.add_ratio("ransac_pcl_100k", "rht_100k");
#else
  report.add_figure("ransac_pcl_built", 0.0);  // configure with -DOSR_BUILD_PCL_BENCH=ON
#endif
  // How time grows with points: 400k/20k holds this many times the points.
  report.add_ratio("psf_400k", "psf_20k");
  report.add_ratio("psf_400k", "psf_100k");
  report.add_ratio("rht_400k", "rht_20k");
#ifdef OSR_HAVE_PCL
  report.add_ratio("ransac_pcl_400k", "ransac_pcl_20k");
#endif
  report.add_figure("points_400k/points_20k", valid_400k / valid_20k);
  if (o.json) {
    nlohmann::json j = report.to_json();
    j["note"] = kNote;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s\n  note: %s\n", report.to_text().c_str(), kNote);
  }
}

}  // namespace

void add_bench_scan_command(CLI::App& bench) {
  auto o = std::make_shared<BenchScanOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "scan", "PSF and RHT floor extraction at 20k/100k/400k points beside PCL's RANSAC");
  cmd->add_option("--runs", o->runs, "timed runs per case")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
