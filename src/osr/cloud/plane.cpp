#include "osr/cloud/plane.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

namespace osr::cloud {

std::string PlaneSupportOptions::validate() const {
  if (min_points < 3) return "min_points must be >= 3";
  if (!(min_extent >= 0)) return "min_extent must be >= 0";
  if (!(normal_agreement_deg > 0 && normal_agreement_deg < 90)) {
    return "normal_agreement_deg must lie in (0, 90)";
  }
  if (!(min_agreeing >= 0 && min_agreeing <= 1)) return "min_agreeing must lie in [0, 1]";
  if (refit_iterations < 1) return "refit_iterations must be >= 1";
  return {};
}

namespace detail {

namespace {
struct Moments {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  std::size_t n = 0;
};

Moments moments(const PointGrid& grid, const std::vector<std::size_t>& indices) {
  Moments m;
  for (std::size_t k : indices) m.mean += grid.points[k].cast<double>();
  m.n = indices.size();
  if (m.n == 0) return m;
  m.mean /= static_cast<double>(m.n);
  for (std::size_t k : indices) {
    const Eigen::Vector3d d = grid.points[k].cast<double>() - m.mean;
    m.cov += d * d.transpose();
  }
  m.cov /= static_cast<double>(m.n);
  return m;
}
}  // namespace

std::optional<Plane> fit_plane(const PointGrid& grid, const std::vector<std::size_t>& indices,
                               const Eigen::Vector3d& viewpoint) {
  if (indices.size() < 3) return std::nullopt;
  const Moments m = moments(grid, indices);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.cov);
  const Eigen::Vector3d ev = eig.eigenvalues();                       // ascending
  if (!(ev(1) > 1e-12) || !(ev(1) > 4 * ev(0))) return std::nullopt;  // collinear or a blob
  Plane p;
  p.normal = eig.eigenvectors().col(0).normalized();
  p.offset = p.normal.dot(m.mean);
  if (p.normal.dot(viewpoint) - p.offset < 0) {
    p.normal = -p.normal;
    p.offset = -p.offset;
  }
  p.rms = std::sqrt(std::max(0.0, ev(0)));
  return p;
}

std::vector<std::size_t> collect_inliers(const PointGrid& grid, const std::vector<char>& available,
                                         const Eigen::Vector3d& normal, double offset,
                                         double tolerance) {
  std::vector<std::size_t> out;
  out.reserve(grid.size());
  const Eigen::Vector3f n = normal.cast<float>();
  const float d = static_cast<float>(offset), tol = static_cast<float>(tolerance);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (available[k] && std::abs(n.dot(grid.points[k]) - d) < tol) out.push_back(k);
  }
  return out;
}

std::optional<Plane> refine_plane(const PointGrid& grid, const std::vector<char>& available,
                                  Eigen::Vector3d normal, double offset, double tolerance,
                                  int iterations, const Eigen::Vector3d& viewpoint) {
  std::optional<Plane> plane;
  // The refits move the plane by far less than the tolerance: search a band three times as
  // wide once, then refit within it.
  const auto band = collect_inliers(grid, available, normal, offset, 3 * tolerance);
  std::vector<std::size_t> inliers;
  inliers.reserve(band.size());
  for (int it = 0; it < iterations; ++it) {
    inliers.clear();
    const Eigen::Vector3f n = normal.cast<float>();
    for (std::size_t k : band) {
      if (std::abs(n.dot(grid.points[k]) - static_cast<float>(offset)) < tolerance) {
        inliers.push_back(k);
      }
    }
    plane = fit_plane(grid, inliers, viewpoint);
    if (!plane) return std::nullopt;
    normal = plane->normal;
    offset = plane->offset;
  }
  plane->inliers = collect_inliers(grid, available, normal, offset, tolerance);
  if (plane->inliers.size() < 3) return std::nullopt;
  return plane;
}

bool plane_supported(const PointGrid& grid, const Plane& plane,
                     const std::vector<Eigen::Vector3f>& normals, const PlaneSupportOptions& o) {
  if (plane.inliers.size() < static_cast<std::size_t>(o.min_points)) return false;
  const Moments m = moments(grid, plane.inliers);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.cov);
  if (std::sqrt(12.0 * std::max(0.0, eig.eigenvalues()(1))) < o.min_extent) return false;
  const double cos_agree = std::cos(o.normal_agreement_deg * M_PI / 180.0);
  std::size_t with_normal = 0, agreeing = 0;
  for (std::size_t k : plane.inliers) {
    if (!normals[k].allFinite()) continue;
    ++with_normal;
    if (std::abs(normals[k].cast<double>().dot(plane.normal)) > cos_agree) ++agreeing;
  }
  return with_normal > 0 && agreeing >= o.min_agreeing * static_cast<double>(with_normal);
}

}  // namespace detail
}  // namespace osr::cloud
