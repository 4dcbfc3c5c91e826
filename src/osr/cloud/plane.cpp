#include "osr/cloud/plane.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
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
  if (!(refit_converged >= 0)) return "refit_converged must be >= 0";
  if (refit_max_points < 0) return "refit_max_points must be >= 0";
  return {};
}

namespace detail {

namespace {

// First and second moments in one pass, about the first point added (so that the sums of
// squares stay small and exact enough in double).
class Moments {
 public:
  void add(const Eigen::Vector3f& p) {
    if (n_ == 0) ref_ = p.cast<double>();
    const double x = p.x() - ref_.x(), y = p.y() - ref_.y(), z = p.z() - ref_.z();
    ++n_;
    sx_ += x, sy_ += y, sz_ += z;
    sxx_ += x * x, sxy_ += x * y, sxz_ += x * z, syy_ += y * y, syz_ += y * z, szz_ += z * z;
  }
  std::size_t count() const { return n_; }

  // The least-squares plane of the points added; nullopt for fewer than 3 or a degenerate set.
  std::optional<PlaneFit> fit(const Eigen::Vector3d& viewpoint) const {
    if (n_ < 3) return std::nullopt;
    const double inv = 1.0 / static_cast<double>(n_);
    const Eigen::Vector3d m(sx_ * inv, sy_ * inv, sz_ * inv);
    Eigen::Matrix3d cov;
    cov << sxx_ * inv, sxy_ * inv, sxz_ * inv, 0, syy_ * inv, syz_ * inv, 0, 0, szz_ * inv;
    cov(1, 0) = cov(0, 1), cov(2, 0) = cov(0, 2), cov(2, 1) = cov(1, 2);
    cov -= m * m.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d ev = eig.eigenvalues();                       // ascending
    if (!(ev(1) > 1e-12) || !(ev(1) > 4 * ev(0))) return std::nullopt;  // collinear or a blob
    PlaneFit f;
    f.eigenvalues = ev;
    Plane& p = f.plane;
    p.normal = eig.eigenvectors().col(0).normalized();
    p.offset = p.normal.dot(m + ref_);
    if (p.normal.dot(viewpoint) - p.offset < 0) {
      p.normal = -p.normal;
      p.offset = -p.offset;
    }
    p.rms = std::sqrt(std::max(0.0, ev(0)));
    return f;
  }

 private:
  std::size_t n_ = 0;
  Eigen::Vector3d ref_ = Eigen::Vector3d::Zero();
  double sx_ = 0, sy_ = 0, sz_ = 0, sxx_ = 0, sxy_ = 0, sxz_ = 0, syy_ = 0, syz_ = 0, szz_ = 0;
};

// The LS fit of the free points among every q-th grid point within `tol` of the plane.
// |n·x − d| < tol is false for a hole (NaN), so holes never count.
Moments sampled_moments(const PointGrid& grid, const std::vector<int>& plane_of_point,
                        const Eigen::Vector3d& normal, double offset, double tol, std::size_t q) {
  Moments m;
  const Eigen::Vector3f n = normal.cast<float>();
  const float d = static_cast<float>(offset), t = static_cast<float>(tol);
  for (std::size_t k = 0; k < grid.size(); k += q) {
    const Eigen::Vector3f& x = grid.points[k];
    if (std::abs(n.dot(x) - d) < t && plane_of_point[k] < 0) m.add(x);
  }
  return m;
}

}  // namespace

std::optional<PlaneFit> fit_plane(const PointGrid& grid, const std::vector<std::size_t>& indices,
                                  const Eigen::Vector3d& viewpoint) {
  Moments m;
  for (std::size_t k : indices) m.add(grid.points[k]);
  return m.fit(viewpoint);
}

std::vector<std::size_t> collect_inliers(const PointGrid& grid,
                                         const std::vector<int>& plane_of_point,
                                         const Eigen::Vector3d& normal, double offset,
                                         double tolerance) {
  std::vector<std::size_t> out;
  out.reserve(grid.size());
  const Eigen::Vector3f n = normal.cast<float>();
  const float d = static_cast<float>(offset), tol = static_cast<float>(tolerance);
  // In blocks, without branches: every index is written, the count advances for inliers.
  constexpr std::size_t kBlock = 1024;
  std::size_t block[kBlock];
  for (std::size_t base = 0; base < grid.size(); base += kBlock) {
    const std::size_t end = std::min(grid.size(), base + kBlock);
    std::size_t c = 0;
    for (std::size_t k = base; k < end; ++k) {
      block[c] = k;
      // False for a hole (NaN).
      c += static_cast<std::size_t>(std::abs(n.dot(grid.points[k]) - d) < tol) &
           static_cast<std::size_t>(plane_of_point[k] < 0);
    }
    out.insert(out.end(), block, block + c);
  }
  return out;
}

std::optional<PlaneFit> refine_plane(const PointGrid& grid, const std::vector<int>& plane_of_point,
                                     Eigen::Vector3d normal, double offset, double tolerance,
                                     const PlaneSupportOptions& o,
                                     const Eigen::Vector3d& viewpoint) {
  const std::size_t target = static_cast<std::size_t>(o.refit_max_points);
  std::size_t q = target > 0 ? std::max<std::size_t>(1, grid.size() / target) : 1;
  std::optional<PlaneFit> fit;
  for (int it = 0; it < o.refit_iterations; ++it) {
    Moments m = sampled_moments(grid, plane_of_point, normal, offset, tolerance, q);
    // A small plane: sample it more densely, so that about `target` of its points take part.
    if (q > 1 && m.count() < target / 4) {
      q = std::max<std::size_t>(1, q * m.count() / target);
      m = sampled_moments(grid, plane_of_point, normal, offset, tolerance, q);
    }
    fit = m.fit(viewpoint);
    if (!fit) return std::nullopt;
    const double sign = fit->plane.normal.dot(normal) < 0 ? -1.0 : 1.0;
    const double moved =
        std::abs(sign * fit->plane.offset - offset) + (sign * fit->plane.normal - normal).norm();
    normal = fit->plane.normal;
    offset = fit->plane.offset;
    if (moved < o.refit_converged) break;
  }
  fit->plane.inliers = collect_inliers(grid, plane_of_point, normal, offset, tolerance);
  if (fit->plane.inliers.size() < 3) return std::nullopt;
  return fit;
}

bool plane_supported(const PointGrid& grid, const PlaneFit& fit, const SampledNormals& normals,
                     const std::vector<int>& plane_of_point, double tolerance,
                     const PlaneSupportOptions& o) {
  const Plane& plane = fit.plane;
  if (plane.inliers.size() < static_cast<std::size_t>(o.min_points)) return false;
  if (std::sqrt(12.0 * std::max(0.0, fit.eigenvalues(1))) < o.min_extent) return false;
  const float cos_agree = static_cast<float>(std::cos(o.normal_agreement_deg * M_PI / 180.0));
  const Eigen::Vector3f n = plane.normal.cast<float>();
  const float d = static_cast<float>(plane.offset), tol = static_cast<float>(tolerance);
  std::size_t with_normal = 0, agreeing = 0;
  for (std::size_t s = 0; s < normals.size(); ++s) {
    const std::uint32_t k = normals.index[s];
    if (!(std::abs(n.dot(grid.points[k]) - d) < tol) || plane_of_point[k] >= 0) continue;
    ++with_normal;
    if (std::abs(normals.normal[s].dot(n)) > cos_agree) ++agreeing;
  }
  return with_normal > 0 && agreeing >= o.min_agreeing * static_cast<double>(with_normal);
}

}  // namespace detail
}  // namespace osr::cloud
