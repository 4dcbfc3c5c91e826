#pragma once
// A plane found in a point grid, and the steps PSF and RHT share: the least-squares (PCA)
// refit on the inliers, inlier collection, and the support test that tells a real plane
// from a locally flat strip of a bottle or from clutter.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "osr/cloud/point_grid.hpp"

namespace osr::cloud {

// n·x = offset in Σr (grid frame), |n| = 1, n pointing towards the viewpoint (the sensor).
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;               // m
  std::vector<std::size_t> inliers;  // grid indices
  double rms = 0.0;                  // m, RMS distance of the inliers from the plane

  double distance(const Eigen::Vector3d& x) const { return normal.dot(x) - offset; }
};

// Planes in the order found, and per grid point the index of its plane (−1: none).
struct PlaneSet {
  std::vector<Plane> planes;
  std::vector<int> plane_of_point;
  long long draws = 0;  // RHT: point triples drawn; PSF: 0
};

// What makes an accepted plane a plane, shared by PSF and RHT.
struct PlaneSupportOptions {
  int min_points = 300;      // inliers a plane needs
  double min_extent = 0.12;  // m: the inliers' narrower in-plane extent (√12·σ) must reach
                             // this; a bottle's visible strip is < 0.08 m wide
  double normal_agreement_deg = 25.0;  // deg: a local normal this close agrees with the plane
  double min_agreeing = 0.5;           // fraction of the inliers with normals that must agree
  int refit_iterations = 3;            // least-squares refit + recollect rounds
  std::string validate() const;
};

namespace detail {

// The least-squares plane (PCA) through the given points; nullopt for fewer than 3 or a
// degenerate (collinear) set. Normal oriented towards `viewpoint`.
std::optional<Plane> fit_plane(const PointGrid& grid, const std::vector<std::size_t>& indices,
                               const Eigen::Vector3d& viewpoint);

// Indices of the points still `available` within `tolerance` of the plane.
std::vector<std::size_t> collect_inliers(const PointGrid& grid, const std::vector<char>& available,
                                         const Eigen::Vector3d& normal, double offset,
                                         double tolerance);

// Refit → recollect, `iterations` times, from a first guess. nullopt if the fit degenerates.
std::optional<Plane> refine_plane(const PointGrid& grid, const std::vector<char>& available,
                                  Eigen::Vector3d normal, double offset, double tolerance,
                                  int iterations, const Eigen::Vector3d& viewpoint);

// True when the plane has enough inliers, extent and agreeing normals.
bool plane_supported(const PointGrid& grid, const Plane& plane,
                     const std::vector<Eigen::Vector3f>& normals, const PlaneSupportOptions& o);

}  // namespace detail
}  // namespace osr::cloud
