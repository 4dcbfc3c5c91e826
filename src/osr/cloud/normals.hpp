#pragma once
// Local surface normals of an organised grid from its grid neighbours (chapter Eq. 19–23,
// ALGORITHMS.md §6.2–6.3): l = x(i+s, j) − x(i, j), m = x(i, j+s) − x(i, j), n = l × m, and
// the normal angles θ = −atan(n^y / n^x), φ = −atan(n^z / √(n^x² + n^y²)).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "osr/cloud/point_grid.hpp"

namespace osr::cloud {

struct NormalOptions {
  int stride = 3;  // s, grid steps: the smallest neighbour interval used (Eq. 19–21)
  // m: s grows, per point and per direction, over holes and until |l| (|m|) reaches this
  // span, so that the span is 5–10× the URG's noise (±10 mm) wherever the beams are dense
  // (6 mm apart at 1 m). 0 with max_stride = stride: the chapter's fixed stride.
  double min_span = 0.04;
  int max_stride = 64;     // grid steps: s grows no further than this (dense clouds need many)
  double max_span = 0.25;  // m: a longer |l| or |m| straddles a depth jump: no normal
  // sin of the smallest angle between l and m; below it the triangle is degenerate.
  double min_sin_angle = 0.2;
  std::string validate() const;
};

// Unit normal per point, canonical with n^x ≥ 0 (ALGORITHMS.md §6.3 "Unoriented normals");
// NaN where the point is a hole, no valid neighbour at a stride in [stride, max_stride]
// reaches min_span in either direction, a span exceeds max_span, or l and m are nearly
// parallel. Never a normal from missing data.
std::vector<Eigen::Vector3f> compute_normals(const PointGrid& grid, const NormalOptions& options);

// The chapter's normal angles (Eq. 20), rad, of a normal (flipped first to n^x ≥ 0): θ, φ in
// [−π/2, π/2]. θ is undefined on the pole n^x = n^y = 0 (returned as 0).
struct NormalAngles {
  double theta = 0.0;
  double phi = 0.0;
};
NormalAngles normal_angles(const Eigen::Vector3d& n);

// The unit normal whose angles (Eq. 20) are (θ, φ): the exact inverse of normal_angles,
// (cos φ cos θ, −cos φ sin θ, −sin φ). ρ = n̂·x is then the true plane offset (Eq. 27 with
// the sign made consistent, ALGORITHMS.md §6.3).
Eigen::Vector3d normal_from_angles(double theta, double phi);

// ρ' of Eq. 27 with the sign consistent with Eq. 20: (x cos θ − y sin θ) cos φ − z sin φ.
double plane_offset(const Eigen::Vector3d& x, double theta, double phi);

}  // namespace osr::cloud
