#pragma once
// Local surface normals of an organised grid from its grid neighbours (chapter Eq. 19–23,
// ALGORITHMS.md §6.2–6.3): l = x(i+s, j) − x(i, j), m = x(i, j+s) − x(i, j), n = l × m, and
// the normal angles θ = −atan(n^y / n^x), φ = −atan(n^z / √(n^x² + n^y²)).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"

namespace osr::cloud {

struct NormalOptions {
  int stride = 3;  // s, grid steps: the smallest neighbour interval used (Eq. 19–21)
  // m: s grows, per point and per direction, over holes and until |l| (|m|) reaches this
  // span, so that the span is 5–10× the URG's noise (±10 mm) wherever the beams are dense
  // (6 mm apart at 1 m). 0 with max_stride = stride: the chapter's fixed stride.
  double min_span = 0.04;
  // m per m of range: the span must also reach this × |x| (x in the cloud's frame, whose
  // origin is near the sensor), as the URG's noise grows with range; 0: min_span alone.
  double span_per_metre = 0.0;
  int max_stride = 64;     // grid steps: s grows no further than this (dense clouds need many)
  double max_span = 0.25;  // m: a longer |l| or |m| straddles a depth jump: no normal
  // sin of the smallest angle between l and m; below it the triangle is degenerate.
  double min_sin_angle = 0.2;
  std::string validate() const;
};

// The normals PSF and RHT vote and test support with: spans of at least 40 mm and 3 % of the
// range (120 mm at 4 m). At 3–5 m the URG's σ reaches 15–20 mm, and 40 mm spans scatter a
// wall's normals beyond the support test's 25°: the shop fronts of the simulated street
// (16 000 points at y = 2.8 m) were never found. A plane needs no fine normals.
inline NormalOptions plane_finding_normals() {
  NormalOptions o;
  o.span_per_metre = 0.03;
  return o;
}

// Unit normal per point, canonical with n^x ≥ 0 (ALGORITHMS.md §6.3 "Unoriented normals");
// NaN where the point is a hole, no valid neighbour at a stride in [stride, max_stride]
// reaches min_span in either direction, a span exceeds max_span, or l and m are nearly
// parallel. Never a normal from missing data.
std::vector<Eigen::Vector3f> compute_normals(const PointGrid& grid, const NormalOptions& options);

// Normals of the points of a sub-lattice only: every `step`-th point (i = 0, step, 2·step, …)
// of every `step`-th row, by the same rules as compute_normals (the neighbours at stride s are
// still the grid's own). The points without a normal are left out. A histogram peak needs a
// few thousand votes, not one per grid point: this is how PSF and RHT keep the normals cheap.
struct SampledNormals {
  int step = 1;  // the lattice's step, grid steps
  // Grid points each normal stands for: step² on a grid, step on a cloud without one
  // (height 1). PSF's votes and stop rule count grid points through it.
  double points_per_normal = 1.0;
  std::vector<std::uint32_t> index;     // grid index of each normal, ascending
  std::vector<Eigen::Vector3f> normal;  // unit, n^x ≥ 0
  std::size_t size() const { return index.size(); }
};
SampledNormals compute_normals_sampled(const PointGrid& grid, const NormalOptions& options,
                                       int step);
// The same lattice taken from normals already computed for every point (compute_normals).
SampledNormals sample_normals(const PointGrid& grid, const std::vector<Eigen::Vector3f>& normals,
                              int step);
// The smallest lattice step ≥ 1 that leaves at most `max_points` lattice points of the grid, or
// `stride` itself when it is > 0.
int lattice_step(const PointGrid& grid, int stride, int max_points);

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

namespace detail {
// atan2(y, x) by a minimax polynomial, |error| < 2e-5 rad (0.001°), several times cheaper
// than std::atan2: enough for histogram bins of 1–2°, and what makes voting cheap.
inline float fast_atan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float hi = std::max(ax, ay), lo = std::min(ax, ay);
  const float a = lo / std::max(hi, 1e-30f), s = a * a;  // atan(a), a ∈ [0, 1]: odd minimax
  const float r0 =
      a * (0.99997726f +
           s * (-0.33262347f +
                s * (0.19354346f + s * (-0.11643287f + s * (0.05265332f - 0.01172120f * s)))));
  // The octant by arithmetic, not branches or selects (the signs of x and y are anyone's
  // guess), so that loops over many normals vectorise.
  const float m1 = static_cast<float>(ay > ax), m2 = static_cast<float>(x < 0);
  const float r1 = r0 + m1 * (1.57079637f - 2 * r0);
  const float r2 = r1 + m2 * (3.14159274f - 2 * r1);
  return std::copysign(r2, y);
}
// normal_angles (Eq. 20) of a normal, by fast_atan2.
inline NormalAngles normal_angles_fast(const Eigen::Vector3f& n_in) {
  const Eigen::Vector3f n = n_in.x() < 0 ? Eigen::Vector3f(-n_in) : n_in;
  const float h = std::sqrt(n.x() * n.x() + n.y() * n.y());
  NormalAngles a;
  a.theta = h > 0 ? -fast_atan2(n.y(), n.x()) : 0.0;
  a.phi = -fast_atan2(n.z(), h);
  return a;
}
}  // namespace detail

}  // namespace osr::cloud
