#include "osr/stereo/target_position.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "osr/core/error.hpp"

namespace osr::stereo {
namespace {

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing up
  double offset = 0;                                  // n·x = offset
  double height(const Eigen::Vector3d& p) const { return normal.dot(p) - offset; }
};

double quantile(std::vector<double> v, double q) {
  const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

// Least-squares plane, refitted three times to the points within 2.5 MADs (at least 1 cm).
std::optional<Plane> fit_floor(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> inliers = points;
  Plane plane;
  for (int it = 0; it < 4; ++it) {
    if (inliers.size() < 20) return std::nullopt;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : inliers) mean += p;
    mean /= static_cast<double>(inliers.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : inliers) cov += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    plane.normal = eig.eigenvectors().col(0);
    if (plane.normal.z() < 0) plane.normal = -plane.normal;
    plane.offset = plane.normal.dot(mean);
    std::vector<double> residuals;
    for (const auto& p : points) residuals.push_back(std::abs(plane.height(p)));
    const double limit = std::max(0.01, 2.5 * 1.4826 * quantile(residuals, 0.5));
    inliers.clear();
    for (const auto& p : points)
      if (std::abs(plane.height(p)) < limit) inliers.push_back(p);
  }
  // A floor is roughly level in Σr and carries most of the ring.
  if (plane.normal.z() < 0.8 || inliers.size() < points.size() / 2) return std::nullopt;
  return plane;
}

}  // namespace

std::string TargetOptions::validate() const {
  if (!(ring > 0)) return "ring must be > 0";
  if (!(min_height_m >= 0)) return "min_height_m must be >= 0";
  if (!(cluster_depth_m > 0)) return "cluster_depth_m must be > 0";
  if (min_points < 3) return "min_points must be >= 3";
  if (!(upright_depth_factor >= 0 && upright_depth_factor <= 1))
    return "upright_depth_factor must be in [0, 1]";
  if (!(lying_depth_factor >= 0 && lying_depth_factor <= 1))
    return "lying_depth_factor must be in [0, 1]";
  return "";
}

std::optional<TargetMeasurement> measure_target(const cv::Mat& disparity,
                                                const RectifiedGeometry& geometry,
                                                const geometry::Transform& robot_from_left_camera,
                                                const std::array<double, 4>& box,
                                                const TargetOptions& options) {
  require_valid(options, "measure_target");
  OSR_CHECK(disparity.type() == CV_32FC1 && disparity.cols == geometry.width &&
                disparity.rows == geometry.height,
            "measure_target: a CV_32FC1 disparity map of the rectified size");
  const auto [bx, by, bw, bh] = box;
  const double mx = options.ring * bw, my = options.ring * bh;
  const int u0 = std::max(0, static_cast<int>(std::floor(bx - mx)));
  const int v0 = std::max(0, static_cast<int>(std::floor(by - my)));
  const int u1 = std::min(disparity.cols - 1, static_cast<int>(std::ceil(bx + bw + mx)));
  const int v1 = std::min(disparity.rows - 1, static_cast<int>(std::ceil(by + bh + my)));
  std::vector<Eigen::Vector3d> inside, ring;  // Σcl
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const float d = disparity.at<float>(v, u);
      if (!(d > 0)) continue;
      const Eigen::Vector3d p = geometry.left_camera_point(u, v, d);
      const bool in = u >= bx && u < bx + bw && v >= by && v < by + bh;
      (in ? inside : ring).push_back(p);
    }
  std::vector<Eigen::Vector3d> ring_robot;
  for (const auto& p : ring) ring_robot.push_back(robot_from_left_camera * p);
  const std::optional<Plane> fitted = fit_floor(ring_robot);
  const Plane floor = fitted.value_or(Plane{});
  std::vector<Eigen::Vector3d> above;
  for (const auto& p : inside)
    if (floor.height(robot_from_left_camera * p) > options.min_height_m) above.push_back(p);
  if (static_cast<int>(above.size()) < options.min_points) return std::nullopt;
  // The densest depth (2 cm bins, smoothed over three) and the points near it.
  std::vector<double> z;
  for (const auto& p : above) z.push_back(p.z());
  const double z_min = *std::min_element(z.begin(), z.end());
  const double z_max = *std::max_element(z.begin(), z.end());
  const int bins = static_cast<int>((z_max - z_min) / 0.02) + 1;
  std::vector<int> hist(static_cast<std::size_t>(bins) + 2, 0);
  for (double zi : z) ++hist[static_cast<std::size_t>((zi - z_min) / 0.02) + 1];
  int best = 1, best_count = -1;
  for (int b = 1; b <= bins; ++b) {
    const int c = hist[b - 1] + hist[b] + hist[b + 1];
    if (c > best_count) best_count = c, best = b;
  }
  const double z_peak = z_min + (best - 0.5) * 0.02;
  std::vector<Eigen::Vector3d> object;
  for (const auto& p : above)
    if (std::abs(p.z() - z_peak) < options.cluster_depth_m) object.push_back(p);
  if (static_cast<int>(object.size()) < options.min_points) return std::nullopt;

  TargetMeasurement m;
  m.object_points = static_cast<int>(object.size());
  m.floor_fitted = fitted.has_value();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : object) c += p;
  c /= static_cast<double>(object.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : object) cov += (p - c) * (p - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d axis = eig.eigenvectors().col(2);
  // Along the axis: the midpoint of the points' extent (2 %–98 %), not their mean, which the
  // wide body pulls away from the neck.
  std::vector<double> along, across;
  const Eigen::Vector3d sight = c.normalized();
  Eigen::Vector3d side = axis.cross(sight);
  const bool elongated = side.norm() > 0.3;
  side = elongated ? side.normalized() : eig.eigenvectors().col(1);
  for (const auto& p : object) {
    along.push_back((p - c).dot(axis));
    across.push_back((p - c).dot(side));
  }
  double low = quantile(along, 0.02), high = quantile(along, 0.98);
  // A standing object's base lies on the floor, whose lowest millimetres were dropped above:
  // its lower end is where the axis meets the fitted floor.
  const Eigen::Vector3d axis_robot = robot_from_left_camera.linear() * axis;
  const bool upright = std::abs(floor.normal.dot(axis_robot)) > 0.9;
  if (fitted && upright) {
    const double t = -floor.height(robot_from_left_camera * c) / floor.normal.dot(axis_robot);
    if (std::abs(t - low) < std::abs(t - high)) {
      low = std::min(low, t);
    } else {
      high = std::max(high, t);
    }
  }
  const double side_mid = 0.5 * (quantile(across, 0.02) + quantile(across, 0.98));
  c += axis * 0.5 * (low + high) + side * side_mid;
  m.surface_left_camera = c;
  if (options.cylinder_correction) {
    // 2 %–98 % of a uniform width is 0.96 of it.
    m.radius_m = 0.5 * (quantile(across, 0.98) - quantile(across, 0.02)) / 0.96;
    const Eigen::Vector3d back = elongated ? (sight - sight.dot(axis) * axis).normalized() : sight;
    c += back * (upright ? options.upright_depth_factor : options.lying_depth_factor) * m.radius_m;
  }
  m.centre_left_camera = c;
  m.centre_robot = robot_from_left_camera * c;
  return m;
}

}  // namespace osr::stereo
