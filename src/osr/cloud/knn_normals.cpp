#include "osr/cloud/knn_normals.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "osr/core/error.hpp"

namespace osr::cloud {

std::string KnnNormalOptions::validate() const {
  if (!(min_span > 0 && max_span >= min_span)) return "need 0 < min_span <= max_span";
  if (!(span_per_metre >= 0 && span_per_metre <= 1)) return "span_per_metre must lie in [0, 1]";
  if (min_neighbours < 3) return "min_neighbours must be >= 3";
  if (max_neighbours < min_neighbours) return "max_neighbours must be >= min_neighbours";
  if (!(min_spread > 0 && min_spread < 1)) return "min_spread must lie in (0, 1)";
  if (!viewpoint.allFinite()) return "viewpoint must be finite";
  return {};
}

namespace {

// The PCA normal of the points `near` (grid indices), at most max_neighbours of them; false
// when they are too few or lie along a line.
bool pca_normal(const PointGrid& grid, const std::vector<std::size_t>& near,
                const KnnNormalOptions& o, Eigen::Vector3f& out) {
  if (near.size() < static_cast<std::size_t>(o.min_neighbours)) return false;
  const std::size_t stride =
      (near.size() + static_cast<std::size_t>(o.max_neighbours) - 1) / o.max_neighbours;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  std::size_t n = 0;
  for (std::size_t q = 0; q < near.size(); q += stride, ++n) {
    const Eigen::Vector3d p = grid.points[near[q]].cast<double>();
    mean += p;
    scatter += p * p.transpose();
  }
  mean /= static_cast<double>(n);
  const Eigen::Matrix3d cov = scatter / static_cast<double>(n) - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
  if (!(ev(2) > 0) || ev(1) < o.min_spread * o.min_spread * ev(2)) return false;
  Eigen::Vector3f nrm = eig.eigenvectors().col(0).cast<float>();
  if (nrm.x() < 0) nrm = -nrm;
  out = nrm;
  return true;
}

// The normal of point k, or false.
bool knn_normal_at(const PointGrid& grid, const PointNeighbours& neighbours, std::size_t k,
                   const KnnNormalOptions& o, std::vector<std::size_t>& near,
                   Eigen::Vector3f& out) {
  const Eigen::Vector3f& x = grid.points[k];
  if (!x.allFinite()) return false;
  const double range = (x.cast<double>() - o.viewpoint).norm();
  double radius = std::min(o.max_span, std::max(o.min_span, o.span_per_metre * range));
  for (;;) {
    neighbours.within(x, static_cast<float>(radius), near);
    if (pca_normal(grid, near, o, out)) return true;
    if (radius >= o.max_span) return false;
    radius = std::min(o.max_span, 2 * radius);
  }
}

}  // namespace

std::vector<Eigen::Vector3f> compute_knn_normals(const PointGrid& grid,
                                                 const PointNeighbours& neighbours,
                                                 const KnnNormalOptions& o) {
  require_valid(o, "compute_knn_normals");
  std::vector<Eigen::Vector3f> normals(grid.size(), PointGrid::hole());
  std::vector<std::size_t> near;
  for (std::size_t k = 0; k < grid.size(); ++k)
    knn_normal_at(grid, neighbours, k, o, near, normals[k]);
  return normals;
}

SampledNormals compute_knn_normals_sampled(const PointGrid& grid, const PointNeighbours& neighbours,
                                           const KnnNormalOptions& o, int step) {
  require_valid(o, "compute_knn_normals_sampled");
  SampledNormals out;
  out.step = std::max(1, step);
  out.points_per_normal = out.step;
  std::vector<std::size_t> near;
  Eigen::Vector3f n;
  for (std::size_t k = 0; k < grid.size(); k += static_cast<std::size_t>(out.step)) {
    if (!knn_normal_at(grid, neighbours, k, o, near, n)) continue;
    out.index.push_back(static_cast<std::uint32_t>(k));
    out.normal.push_back(n);
  }
  return out;
}

}  // namespace osr::cloud
