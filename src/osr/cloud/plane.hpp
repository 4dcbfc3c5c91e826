#pragma once
// A plane found in a point grid, and the steps PSF and RHT share: the least-squares (PCA)
// refit on the inliers, inlier collection, and the support test that tells a real plane
// from a locally flat strip of a bottle or from clutter.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "osr/cloud/normals.hpp"
#include "osr/core/point_grid.hpp"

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
  // Least-squares refit + recollect rounds at most. Each round refits the points within the
  // tolerance of the last fit; with noise near the tolerance (σ ≈ 11 mm at 2.2 m) the band
  // truncates the spread and a tilted first guess is pulled back only slowly, so the rounds go
  // on until the plane moves by less than refit_converged.
  int refit_iterations = 10;
  double refit_converged = 1e-4;  // m: |Δoffset| + |Δnormal|·1 m below which refits stop
  // The refits fit the inliers among every q-th grid point, q chosen so that about this many
  // take part (a plane's LS fit from 4096 points errs by σ/64 ≈ 0.1 mm); 0: q = 1, every
  // inlier. The final inlier set always holds every point within the tolerance.
  int refit_max_points = 4096;
  std::string validate() const;
};

namespace detail {

// A least-squares plane and the spread of the points it was fitted to.
struct PlaneFit {
  Plane plane;                                            // inliers empty unless collected
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();  // m², their covariance, ascending
};

// The least-squares plane (PCA) through the given points; nullopt for fewer than 3 or a
// degenerate (collinear) set. Normal oriented towards `viewpoint`.
std::optional<PlaneFit> fit_plane(const PointGrid& grid, const std::vector<std::size_t>& indices,
                                  const Eigen::Vector3d& viewpoint);

// Indices of the points still free (plane_of_point < 0; holes never count) within `tolerance`
// of the plane.
std::vector<std::size_t> collect_inliers(const PointGrid& grid,
                                         const std::vector<int>& plane_of_point,
                                         const Eigen::Vector3d& normal, double offset,
                                         double tolerance);

// Refit → recollect, up to o.refit_iterations times (until converged), from a first guess, on about
// o.refit_max_points of the free inliers; then every free point within `tolerance` of the
// last fit is collected into plane.inliers. nullopt if a fit degenerates.
std::optional<PlaneFit> refine_plane(const PointGrid& grid, const std::vector<int>& plane_of_point,
                                     Eigen::Vector3d normal, double offset, double tolerance,
                                     const PlaneSupportOptions& o,
                                     const Eigen::Vector3d& viewpoint);

// True when the plane has enough inliers and extent, and enough of the sampled normals at its
// inliers (free points within `tolerance`) agree with it.
bool plane_supported(const PointGrid& grid, const PlaneFit& fit, const SampledNormals& normals,
                     const std::vector<int>& plane_of_point, double tolerance,
                     const PlaneSupportOptions& o);

}  // namespace detail
}  // namespace osr::cloud
