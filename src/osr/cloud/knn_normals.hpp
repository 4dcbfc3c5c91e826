#pragma once
// Local surface normals of a cloud without a grid (ALGORITHMS.md §6.2's normals where there
// are no grid neighbours): the least-squares plane (PCA) of the points within a span of each
// point, found in a k-d tree. The span follows the grid normals' rule (plane_finding_normals:
// at least 40 mm and 3 % of the range), so that the URG's noise tilts them as little; where
// the points within it lie along a line (tilt lines farther apart than the span), it doubles,
// up to max_span.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "osr/cloud/normals.hpp"
#include "osr/cloud/point_neighbours.hpp"
#include "osr/core/point_grid.hpp"

namespace osr::cloud {

struct KnnNormalOptions {
  double min_span = 0.04;        // m: the neighbourhood's radius, at least
  double span_per_metre = 0.03;  // m per m of range from `viewpoint`: and at least this × range
  double max_span = 0.25;        // m: the radius grows no further (beyond: no normal)
  int min_neighbours = 6;        // points (the point itself included) a normal needs
  int max_neighbours = 64;       // the PCA uses at most this many of them (evenly taken)
  // √(λ₂/λ₁) of the neighbourhood's covariance below which its points lie along a line
  // (no surface to take a normal of): the radius doubles.
  double min_spread = 0.2;
  Eigen::Vector3d viewpoint{0.0, 0.0, 0.4};  // m: where the range is measured from
  std::string validate() const;
};

// Unit normal per grid point, canonical with n^x ≥ 0; NaN at holes and where no radius up to
// max_span holds min_neighbours points that span a surface.
std::vector<Eigen::Vector3f> compute_knn_normals(const PointGrid& grid,
                                                 const PointNeighbours& neighbours,
                                                 const KnnNormalOptions& options);

// The normals of every `step`-th point only (grid index 0, step, 2·step, … of a cloud stored
// without a grid), points_per_normal = the points each stands for. What PSF votes with.
SampledNormals compute_knn_normals_sampled(const PointGrid& grid, const PointNeighbours& neighbours,
                                           const KnnNormalOptions& options, int step);

}  // namespace osr::cloud
