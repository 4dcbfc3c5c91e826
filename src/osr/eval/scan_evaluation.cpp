#include "osr/eval/scan_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace osr::eval {

namespace {
double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180 / M_PI;
}
}  // namespace

ScanTruth scan_truth(const synthetic::SyntheticScene& scene) {
  ScanTruth t;
  t.has_floor = !scene.planes.empty();
  if (t.has_floor) {
    t.floor_normal = scene.planes[0].normal.normalized();
    t.floor_offset = scene.planes[0].offset;
  }
  for (std::size_t k = 0; k < scene.cylinders.size(); ++k) {
    const synthetic::SyntheticCylinder& c = scene.cylinders[k];
    TrueObject o;
    o.center = c.center;
    o.axis = c.axis.normalized();
    o.radius = c.radius;
    o.length = c.length;
    o.standing = angle_deg(c.axis, t.floor_normal) < 1.0;
    o.label = kLabelObjectBase + static_cast<std::uint32_t>(k);
    t.objects.push_back(o);
  }
  return t;
}

SceneScore score_scan(const ScanTruth& truth, const PointGrid& grid,
                      const cloud::ScanMeasurement& m, const ScoreOptions& o) {
  SceneScore s;
  const bool labels = grid.has_labels();
  std::vector<std::size_t> points(truth.objects.size(), 0);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!labels || !grid.points[k].allFinite()) continue;
    s.floor_truth += grid.labels[k] == kLabelFloor;
    for (std::size_t t = 0; t < truth.objects.size(); ++t) {
      points[t] += grid.labels[k] == truth.objects[t].label;
    }
  }
  if (m.floor && truth.has_floor) {
    const cloud::Plane& floor = m.planes.planes[*m.floor];
    s.floor_found = true;
    s.floor_inliers = floor.inliers.size();
    for (std::size_t k : floor.inliers) {
      s.floor_true_positive += labels && grid.labels[k] == kLabelFloor;
    }
    s.floor_angle_error_deg = angle_deg(floor.normal, truth.floor_normal);
  }
  // Closest pairs first, each true and each measured object used once.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t t = 0; t < truth.objects.size(); ++t) {
    for (std::size_t k = 0; k < m.objects.size(); ++k) {
      const double d = (m.objects[k].posture.center - truth.objects[t].center).norm();
      if (d < o.match_distance) pairs.emplace_back(d, t, k);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> match(truth.objects.size(), -1);
  std::vector<char> claimed(m.objects.size(), 0);
  for (const auto& [d, t, k] : pairs) {
    if (match[t] >= 0 || claimed[k]) continue;
    match[t] = static_cast<int>(k);
    claimed[k] = 1;
  }
  const Eigen::Vector3d n = truth.floor_normal.normalized();
  for (std::size_t t = 0; t < truth.objects.size(); ++t) {
    const TrueObject& c = truth.objects[t];
    BottleScore b;
    b.cls = c.cls;
    b.truly_standing = c.standing;
    b.points = points[t];
    b.distance = std::hypot(c.center.x(), c.center.y());
    b.scored = b.distance >= o.min_distance && b.distance <= o.max_distance &&
               b.points >= static_cast<std::size_t>(std::max(0, o.min_points));
    if (match[t] >= 0) {
      const cloud::BottlePosture& p = m.objects[match[t]].posture;
      b.detected = true;
      b.pose_correct = p.standing == b.truly_standing;
      b.center_offset = p.center - c.center;
      b.center_error = b.center_offset.norm();
      b.axis_error_deg = angle_deg(p.axis, c.axis);
      if (!b.truly_standing && !p.standing) {
        const double truth_yaw = cloud::yaw_in_floor(c.axis, n);
        const double d = std::fmod(std::abs(p.yaw - truth_yaw), M_PI);
        b.yaw_error_deg = std::min(d, M_PI - d) * 180 / M_PI;
      }
    }
    s.bottles.push_back(b);
  }
  s.unmatched_objects = static_cast<std::size_t>(std::count(claimed.begin(), claimed.end(), 0));
  return s;
}

SceneScore score_scan(const synthetic::SyntheticScene& scene, const PointGrid& grid,
                      const cloud::ScanMeasurement& m, double match_distance) {
  ScoreOptions o;
  o.match_distance = match_distance;
  o.min_distance = 0.0;
  o.max_distance = 1e9;
  o.min_points = 0;
  return score_scan(scan_truth(scene), grid, m, o);
}

}  // namespace osr::eval
