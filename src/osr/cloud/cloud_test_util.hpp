#pragma once
// Scenes and truth comparisons shared by the cloud tests.

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "osr/cloud/plane.hpp"
#include "osr/core/units.hpp"
#include "osr/synthetic/synthetic_scene.hpp"

namespace osr::cloud::testing {

using ::osr::kDeg;

// Issue 6 tolerances: plane to 0.5° and 5 mm, cylinder centre to 10 mm and axis to 3°.
inline constexpr double kPlaneAngleTolDeg = 0.5;
inline constexpr double kPlaneOffsetTol = 0.005;  // m
inline constexpr double kCentreTol = 0.010;       // m
inline constexpr double kAxisTolDeg = 3.0;

// Bottles and balls in the air, no plane anywhere.
inline synthetic::SyntheticScene planeless_scene(std::uint64_t seed) {
  synthetic::SyntheticScene scene;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 6; ++k) {
    scene.spheres.push_back({{1.2 + 0.4 * u(rng), 0.6 * u(rng), 0.1 + 0.1 * u(rng)}, 0.12});
    scene.cylinders.push_back({{0.9 + 0.3 * u(rng), 0.5 * u(rng), 0.15 * u(rng)},
                               Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized(),
                               0.04,
                               0.25});
  }
  return scene;
}

// A floor through the robot origin, its normal tilted from z by `tilt` about `about`.
inline synthetic::SyntheticPlane tilted_floor(
    double tilt, const Eigen::Vector3d& about = Eigen::Vector3d::UnitY()) {
  synthetic::SyntheticPlane floor;
  floor.normal = Eigen::AngleAxisd(tilt, about.normalized()) * Eigen::Vector3d::UnitZ();
  floor.offset = 0.0;
  return floor;
}

// Angle between two unoriented directions, deg.
inline double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) / kDeg;
}

// Offset difference of a found plane against the truth, with the normals aligned.
inline double offset_error(const Plane& found, const synthetic::SyntheticPlane& truth) {
  const double s = found.normal.dot(truth.normal) >= 0 ? 1.0 : -1.0;
  return std::abs(s * found.offset - truth.offset);
}

inline PointGrid render(const synthetic::SyntheticScene& scene, std::uint64_t seed,
                        const synthetic::SyntheticScanOptions& options = {}) {
  std::mt19937_64 rng(seed);
  return synthetic::render_synthetic_scan(scene, options, rng);
}

// Precision and recall of a plane's inliers against the points labelled `label`.
struct PrecisionRecall {
  double precision = 0, recall = 0;
};
inline PrecisionRecall precision_recall(const PointGrid& grid, const Plane& plane,
                                        std::uint32_t label) {
  std::size_t tp = 0, truth = 0;
  for (std::size_t k : plane.inliers) tp += grid.labels[k] == label;
  for (std::size_t k = 0; k < grid.size(); ++k)
    truth += grid.points[k].allFinite() && grid.labels[k] == label;
  return {plane.inliers.empty() ? 0.0 : static_cast<double>(tp) / plane.inliers.size(),
          truth == 0 ? 0.0 : static_cast<double>(tp) / truth};
}

}  // namespace osr::cloud::testing
