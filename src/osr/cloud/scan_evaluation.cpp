#include "osr/cloud/scan_evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace osr::cloud {

namespace {
double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180 / M_PI;
}
}  // namespace

SceneScore score_scan(const SyntheticScene& scene, const PointGrid& grid, const ScanMeasurement& m,
                      double match_distance) {
  SceneScore s;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    s.floor_truth +=
        grid.points[k].allFinite() && grid.has_labels() && grid.labels[k] == kLabelFloor;
  }
  if (m.floor >= 0 && !scene.planes.empty()) {
    const Plane& floor = m.planes.planes[m.floor];
    s.floor_found = true;
    s.floor_inliers = floor.inliers.size();
    for (std::size_t k : floor.inliers) {
      s.floor_true_positive += grid.has_labels() && grid.labels[k] == kLabelFloor;
    }
    s.floor_angle_error_deg = angle_deg(floor.normal, scene.planes[0].normal);
  }
  std::vector<char> claimed(m.objects.size(), 0);
  for (const SyntheticCylinder& c : scene.cylinders) {
    BottleScore b;
    const Eigen::Vector3d n =
        scene.planes.empty() ? Eigen::Vector3d::UnitZ() : scene.planes[0].normal;
    b.truly_standing = angle_deg(c.axis, n) < 1.0;
    b.distance = std::hypot(c.center.x(), c.center.y());
    int best = -1;
    double best_d = match_distance;
    for (std::size_t o = 0; o < m.objects.size(); ++o) {
      const double d = (m.objects[o].posture.center - c.center).norm();
      if (!claimed[o] && d < best_d) best = static_cast<int>(o), best_d = d;
    }
    if (best >= 0) {
      claimed[best] = 1;
      const BottlePosture& p = m.objects[best].posture;
      b.detected = true;
      b.pose_correct = p.standing == b.truly_standing;
      b.center_error = best_d;
      b.axis_error_deg = angle_deg(p.axis, c.axis);
      if (!b.truly_standing && !p.standing) {
        const double truth_yaw = yaw_in_floor(c.axis, n);
        double d = std::fmod(std::abs(p.yaw - truth_yaw), M_PI);
        b.yaw_error_deg = std::min(d, M_PI - d) * 180 / M_PI;
      }
    }
    s.bottles.push_back(b);
  }
  s.unmatched_objects = static_cast<std::size_t>(std::count(claimed.begin(), claimed.end(), 0));
  return s;
}

}  // namespace osr::cloud
