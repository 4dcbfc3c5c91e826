#pragma once
// Plane Segment Finder (Okada et al., ICRA 2001; chapter §3.2, ALGORITHMS.md §6): local
// normals vote into a (θ, φ) histogram (Eq. 20); its peak is a plane orientation; the
// offsets ρ' (Eq. 27, sign made consistent) of the points that support it vote into a 1-D
// histogram whose peak is the plane's offset; points within a tolerance are its inliers.
// The plane is refined by least squares, removed, and the search repeats (walls, kerbs)
// until no peak has enough support.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "osr/cloud/normals.hpp"
#include "osr/cloud/plane.hpp"
#include "osr/core/point_grid.hpp"

namespace osr::cloud {

// Defaults from the URG-04LX's error model: ±10 mm (read as 2σ, σ = 5 mm) within 1 m,
// ±1 % beyond, so σ ≈ 5–10 mm at 0.5–2 m.
struct PsfOptions {
  NormalOptions normals = plane_finding_normals();  // how the local normals are taken (Eq. 19–23)
  PlaneSupportOptions support;                      // what an accepted plane must have
  double angle_bin_deg = 2.0;                       // deg: θ and φ bin width (§6.3: 1–2°)
  double rho_bin = 0.005;                           // m: ρ' bin width (§6.3: 5 mm)
  double tolerance = 0.02;  // m: inlier distance, 2σ at 2 m (§6.3: 15–20 mm)
  // deg: normals within this of the histogram peak refine its direction (mean shift) and
  // vote for ρ'; local normals at a 40 mm span scatter by ≈ 10° under the URG's noise.
  double peak_window_deg = 15.0;
  // Smoothed (3×3) peak height below which the search stops, counted in grid points: with a
  // voting lattice of step k (vote_stride) each vote stands for k² points.
  int min_votes = 40;
  int max_planes = 8;      // planes at most
  int max_rejections = 4;  // peaks in a row that fail the support test before it stops
  // deg: each normal votes in two working frames whose poles are orthogonal, skipping the
  // frame in which it lies within (90° − this) of the pole (§6.3 "Singular directions").
  double polar_cap_deg = 55.0;
  // Σr: the expected floor normal; working frame A puts it at θ = φ = 0, far from the
  // pole and the seam n^x = 0.
  Eigen::Vector3d expected_floor_normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d viewpoint{0.0, 0.0, 0.4};  // Σr, m: where the sensor is; normals face it
  // Grid steps between the points whose normals vote, along rows and along columns: 1, every
  // point votes (the chapter's letter); k, the points of a uniform sub-lattice, one in k².
  // The peaks need a few thousand votes, not 10⁵, and the plane itself comes from the
  // least-squares refit and the inlier test over every point. 0: the smallest step that
  // leaves at most max_voters lattice points.
  int vote_stride = 0;
  int max_voters = 8192;  // lattice points at most, with vote_stride 0
  std::string validate() const;
};

namespace detail {
// The (θ, φ) histogram bin (θ index × bins + φ index) of each normal (x, y, z), x ≥ 0, with
// h = √(x² + y²), by Eq. 20 over [−90°, 90°]² in `bins` bins each way; −1 where |φ| >
// max_phi (rad, a polar cap). Exposed for its test.
void angle_bins(const float* xs, const float* ys, const float* zs, const float* hs,
                std::size_t count, int bins, float max_phi, std::int32_t* out);
}  // namespace detail

// All planes PSF finds, in order of their histogram peaks (none found: an empty set, not an
// error). Only the voting lattice's normals are computed. Bad options throw
// osr::InvalidOptions; normals of another size than the grid osr::ContractViolation.
PlaneSet find_planes_psf(const PointGrid& grid, const PsfOptions& options);
// The same with normals already computed (compute_normals with options.normals); those of
// the voting lattice vote.
PlaneSet find_planes_psf(const PointGrid& grid, const std::vector<Eigen::Vector3f>& normals,
                         const PsfOptions& options);
// The same with the voting normals already taken (compute_knn_normals_sampled, for a cloud
// without a grid); their points_per_normal weighs each vote.
PlaneSet find_planes_psf(const PointGrid& grid, const SampledNormals& voters,
                         const PsfOptions& options);

}  // namespace osr::cloud
