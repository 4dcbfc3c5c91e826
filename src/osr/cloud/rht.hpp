#pragma once
// Randomized Hough Transform plane detection (Xu, Oja & Kultanen 1990; Borrmann et al. 2011;
// ALGORITHMS.md §7.2–7.4): random point triples (drawn near each other in the grid) give
// planes (θ, φ, ρ) that vote into a sparse ball accumulator, whose cells have about equal
// area on the sphere of normals; a cell that reaches the threshold is a plane candidate,
// refined by least squares on its inliers, accepted if it has support, and removed.

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "osr/cloud/normals.hpp"
#include "osr/cloud/plane.hpp"
#include "osr/core/point_grid.hpp"

namespace osr::cloud {

struct RhtOptions {
  NormalOptions normals = plane_finding_normals();  // local normals, used only for the support test
  PlaneSupportOptions support;                      // what an accepted plane must have
  double min_distance = 0.05;  // m: d_min, shortest side of a triple (§7.3: 30 mm)
  // m: d_max, longest side of a triple. Wide triples tilt less under the URG's noise: with
  // 0.5 m the shop front 3–5 m away (σ 15–20 mm) never filled a cell.
  double max_distance = 1.0;
  int sample_window = 60;  // grid steps: p2, p3 are drawn within this of p1 (local sampling)
  // m: a cloud without a grid (height 1): p2, p3 are drawn from p1's cube of this side in a
  // lattice of cubes (local sampling without grid neighbours).
  double sample_cell = 0.5;
  double tolerance = 0.02;     // m: ε, inlier distance (2σ of the URG at 2 m)
  double angle_bin_deg = 2.0;  // deg: φ ring width and θ cell width on the equator
  double rho_bin = 0.01;       // m: ρ cell width
  double rho_max = 6.0;        // m: offsets beyond are not voted
  int threshold = 40;          // t: votes that make a cell a plane candidate
  int max_planes = 8;          // MaxPlanes
  // MinSizeAllPoints: stop below this share of the start (3DTK: 20 %; a floor alone often
  // holds more than 80 % of a tilt scan, and the walls behind it must still be found).
  double min_remaining_fraction = 0.02;
  int trash_max = 10;            // TrashMax: candidates in a row that fail the support test
  long long max_draws = 200000;  // triples drawn at most (the search always ends)
  // Stop after this many draws without an accepted plane: what is left has none.
  long long max_draws_without_plane = 50000;
  // When set, stop after the first plane within floor_angle_deg of expected_floor_normal.
  bool floor_only = false;
  Eigen::Vector3d expected_floor_normal = Eigen::Vector3d::UnitZ();  // Σr
  double floor_angle_deg = 20.0;             // deg: how close (§7.3: about 15°)
  Eigen::Vector3d viewpoint{0.0, 0.0, 0.4};  // Σr, m: the accumulator's origin; normals face it
  // Grid steps between the points whose normals the support test checks (a uniform
  // sub-lattice, one point in k²; 1: every point). 0: the smallest step that leaves at most
  // max_support_normals lattice points. The test needs a share, not every normal.
  int support_normal_stride = 0;
  int max_support_normals = 8192;  // lattice points at most, with support_normal_stride 0
  std::string validate() const;
};

// All planes RHT finds (or only the floor, with floor_only). Deterministic for a given rng
// state; out.draws counts the triples drawn. Only the support lattice's normals are computed.
// Bad options throw osr::InvalidOptions; normals of another size than the grid
// osr::ContractViolation.
PlaneSet find_planes_rht(const PointGrid& grid, const RhtOptions& options, std::mt19937_64& rng);
// The same with normals already computed (compute_normals); those of the support lattice count.
PlaneSet find_planes_rht(const PointGrid& grid, const std::vector<Eigen::Vector3f>& normals,
                         const RhtOptions& options, std::mt19937_64& rng);
// The same with the support test's normals already taken (compute_knn_normals_sampled).
PlaneSet find_planes_rht(const PointGrid& grid, const SampledNormals& support,
                         const RhtOptions& options, std::mt19937_64& rng);

namespace detail {
// The ball accumulator's cell key of a unit normal (θ ∈ [0, 2π) from atan2(n_y, n_x),
// φ = acos(n_z)) and offset ρ ≥ 0: φ rings of equal width, each with a θ cell count
// proportional to sin φ. Exposed for its tests.
struct BallAccumulatorLayout {
  double angle_bin = 0.0;  // rad
  double rho_bin = 0.0;    // m
  int rings = 0;
  std::vector<int> cells_in_ring;
  BallAccumulatorLayout(double angle_bin_rad, double rho_bin_m);
  long long key(const Eigen::Vector3d& unit_normal, double rho) const;
  int total_angular_cells() const;
};
}  // namespace detail

}  // namespace osr::cloud
