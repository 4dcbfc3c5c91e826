#include "osr/synthetic/synthetic_scene.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "osr/core/error.hpp"

namespace osr::synthetic {

std::string SyntheticScanOptions::validate() const {
  if (auto e = kinematics.validate(); !e.empty()) return "kinematics: " + e;
  if (auto e = urg.validate(); !e.empty()) return "urg: " + e;
  if (half_width_steps < 0) return "half_width_steps must be >= 0";
  if (!(tilt_step > 0) || !(tilt_max >= tilt_min))
    return "need tilt_step > 0, tilt_max >= tilt_min";
  if (!(max_range > min_range && min_range >= 0)) return "need 0 <= min_range < max_range";
  if (!(accuracy_near >= 0 && accuracy_far_fraction >= 0 && sigma_per_accuracy >= 0)) {
    return "noise parameters must be >= 0";
  }
  if (!(edge_dropout >= 0 && edge_dropout <= 1 && random_dropout >= 0 && random_dropout <= 1)) {
    return "dropout probabilities must lie in [0, 1]";
  }
  return {};
}

namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

double hit_cylinder(const SyntheticCylinder& c, const Eigen::Vector3d& o,
                    const Eigen::Vector3d& d) {
  const Eigen::Vector3d a = c.axis.normalized();
  const Eigen::Vector3d oc = o - c.center;
  const Eigen::Vector3d dp = d - a * d.dot(a), op = oc - a * oc.dot(a);
  double best = kNoHit;
  const double qa = dp.squaredNorm(), qb = 2 * dp.dot(op),
               qc = op.squaredNorm() - c.radius * c.radius;
  const double disc = qb * qb - 4 * qa * qc;
  if (qa > 1e-12 && disc >= 0) {
    for (double s : {-1.0, 1.0}) {
      const double t = (-qb + s * std::sqrt(disc)) / (2 * qa);
      if (t > 0 && std::abs((oc + t * d).dot(a)) <= c.length / 2) best = std::min(best, t);
    }
  }
  for (double s : {-1.0, 1.0}) {  // end caps
    const double denom = d.dot(a);
    if (std::abs(denom) < 1e-12) continue;
    const double t = (s * c.length / 2 - oc.dot(a)) / denom;
    const Eigen::Vector3d p = oc + t * d;
    if (t > 0 && (p - a * p.dot(a)).norm() <= c.radius) best = std::min(best, t);
  }
  return best;
}

double hit_sphere(const SyntheticSphere& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d oc = o - s.center;
  const double b = oc.dot(d), c = oc.squaredNorm() - s.radius * s.radius;
  const double disc = b * b - c;
  if (disc < 0) return kNoHit;
  const double t0 = -b - std::sqrt(disc), t1 = -b + std::sqrt(disc);
  return t0 > 0 ? t0 : (t1 > 0 ? t1 : kNoHit);
}

}  // namespace

PointGrid render_synthetic_scan(const SyntheticScene& scene, const SyntheticScanOptions& o,
                                std::mt19937_64& rng) {
  require_valid(o, "render_synthetic_scan");
  const int width = 2 * o.half_width_steps + 1;
  const int height =
      static_cast<int>(std::floor((o.tilt_max - o.tilt_min) / o.tilt_step + 1e-9)) + 1;
  PointGrid grid(width, height);
  grid.labels.assign(grid.size(), kLabelNone);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> range(width);
  std::vector<std::uint32_t> label(width);
  for (int j = 0; j < height; ++j) {
    const double beta = o.tilt_min + j * o.tilt_step;
    const geometry::Transform robot_from_lrf = o.kinematics.robot_from_lrf({o.pan, beta, 0.0});
    const Eigen::Vector3d origin = robot_from_lrf.translation();
    std::vector<Eigen::Vector3d> dirs(width);
    for (int i = 0; i < width; ++i) {
      const int step = o.urg.front_step - o.half_width_steps + i;
      const double a = o.urg.step_angle(step);
      dirs[i] = robot_from_lrf.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      double best = kNoHit;
      std::uint32_t lab = kLabelNone;
      for (const auto& p : scene.planes) {
        const double denom = p.normal.dot(dirs[i]);
        if (std::abs(denom) < 1e-12) continue;
        const double t = (p.offset - p.normal.dot(origin)) / denom;
        if (t > 0 && t < best) best = t, lab = p.label;
      }
      for (std::size_t c = 0; c < scene.cylinders.size(); ++c) {
        const double t = hit_cylinder(scene.cylinders[c], origin, dirs[i]);
        if (t < best) best = t, lab = kLabelObjectBase + static_cast<std::uint32_t>(c);
      }
      for (const auto& s : scene.spheres) {
        const double t = hit_sphere(s, origin, dirs[i]);
        if (t < best) best = t, lab = kLabelClutter;
      }
      range[i] = best;
      label[i] = lab;
    }
    for (int i = 0; i < width; ++i) {
      const double r = range[i];
      if (!(r >= o.min_range && r <= o.max_range)) continue;
      const bool edge = (i > 0 && !(std::abs(range[i - 1] - r) < o.edge_jump)) ||
                        (i + 1 < width && !(std::abs(range[i + 1] - r) < o.edge_jump));
      if (edge && uniform(rng) < o.edge_dropout) continue;
      if (uniform(rng) < o.random_dropout) continue;
      const double accuracy = r <= 1.0 ? o.accuracy_near : o.accuracy_far_fraction * r;
      const double measured =
          std::round((r + o.sigma_per_accuracy * accuracy * gauss(rng)) * 1000) / 1000;
      grid.at(i, j) = (origin + measured * dirs[i]).cast<float>();
      grid.labels[grid.index(i, j)] = label[i];
    }
  }
  return grid;
}

namespace {
void floor_axes(const Eigen::Vector3d& n, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - n * n.x();
  if (x.norm() < 0.1) x = Eigen::Vector3d::UnitY() - n * n.y();
  e1 = x.normalized();
  e2 = n.cross(e1);
}
}  // namespace

SyntheticCylinder lying_bottle(const SyntheticPlane& floor, const Eigen::Vector3d& foot, double yaw,
                               double radius, double length) {
  const Eigen::Vector3d n = floor.normal.normalized();
  Eigen::Vector3d e1, e2;
  floor_axes(n, e1, e2);
  const Eigen::Vector3d on_floor = foot - n * (n.dot(foot) - floor.offset);
  return {on_floor + n * radius, std::cos(yaw) * e1 + std::sin(yaw) * e2, radius, length};
}

SyntheticCylinder standing_bottle(const SyntheticPlane& floor, const Eigen::Vector3d& foot,
                                  double radius, double length) {
  const Eigen::Vector3d n = floor.normal.normalized();
  const Eigen::Vector3d on_floor = foot - n * (n.dot(foot) - floor.offset);
  return {on_floor + n * (length / 2), n, radius, length};
}

SyntheticScene random_scene(const RandomSceneOptions& o, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SyntheticScene scene;
  const double tilt = o.max_floor_tilt * u(rng), tilt_dir = 2 * M_PI * u(rng);
  SyntheticPlane floor;
  floor.normal =
      Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(tilt_dir), std::sin(tilt_dir), 0)) *
      Eigen::Vector3d::UnitZ();
  floor.offset = 0.0;
  scene.planes.push_back(floor);
  if (u(rng) < 0.5) {
    const double heading = (u(rng) - 0.5) * 40 * M_PI / 180;
    SyntheticPlane wall;
    wall.normal = -Eigen::Vector3d(std::cos(heading), std::sin(heading), 0);
    wall.offset = -(2.0 + u(rng));
    wall.label = kLabelWall;
    scene.planes.push_back(wall);
  }
  const int bottles =
      o.min_bottles + static_cast<int>(u(rng) * (o.max_bottles - o.min_bottles + 1));
  std::vector<Eigen::Vector3d> feet;
  for (int b = 0, attempts = 0; b < std::min(bottles, o.max_bottles) && attempts < 200;
       ++attempts) {
    const double dist = o.min_distance + (o.max_distance - o.min_distance) * u(rng);
    const double bearing = (u(rng) - 0.5) * 70 * M_PI / 180;
    const Eigen::Vector3d foot(dist * std::cos(bearing), dist * std::sin(bearing), 0);
    bool apart = true;
    for (const auto& f : feet) apart = apart && (f - foot).norm() > 0.4;
    if (!apart) continue;
    feet.push_back(foot);
    const double radius = 0.030 + 0.015 * u(rng), length = 0.15 + 0.15 * u(rng);
    if (u(rng) < 0.7) {
      scene.cylinders.push_back(lying_bottle(floor, foot, (u(rng) - 0.5) * M_PI, radius, length));
    } else {
      scene.cylinders.push_back(standing_bottle(floor, foot, radius, length));
    }
    ++b;
  }
  return scene;
}

PointGrid shuffled_row(const PointGrid& grid, std::uint64_t seed) {
  std::vector<std::size_t> valid;
  for (std::size_t k = 0; k < grid.size(); ++k)
    if (grid.points[k].allFinite()) valid.push_back(k);
  std::mt19937_64 rng(seed);
  std::shuffle(valid.begin(), valid.end(), rng);
  PointGrid row(static_cast<int>(valid.size()), 1);
  if (grid.has_labels()) row.labels.resize(valid.size());
  for (std::size_t q = 0; q < valid.size(); ++q) {
    row.points[q] = grid.points[valid[q]];
    if (grid.has_labels()) row.labels[q] = grid.labels[valid[q]];
  }
  return row;
}

}  // namespace osr::synthetic
