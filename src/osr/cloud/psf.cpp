#include "osr/cloud/psf.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace osr::cloud {

std::string PsfOptions::validate() const {
  if (auto e = normals.validate(); !e.empty()) return "normals: " + e;
  if (auto e = support.validate(); !e.empty()) return "support: " + e;
  if (!(angle_bin_deg > 0 && angle_bin_deg <= 30)) return "angle_bin_deg must lie in (0, 30]";
  if (!(rho_bin > 0)) return "rho_bin must be > 0";
  if (!(tolerance > 0)) return "tolerance must be > 0";
  if (!(peak_window_deg > 0 && peak_window_deg < 90)) return "peak_window_deg must lie in (0, 90)";
  if (min_votes < 1) return "min_votes must be >= 1";
  if (max_planes < 0 || max_rejections < 0) return "max_planes and max_rejections must be >= 0";
  if (!(polar_cap_deg >= 45 && polar_cap_deg < 90)) return "polar_cap_deg must lie in [45, 90)";
  if (!(expected_floor_normal.norm() > 0)) return "expected_floor_normal must be non-zero";
  if (!viewpoint.allFinite()) return "viewpoint must be finite";
  return {};
}

namespace {

constexpr double kDeg = M_PI / 180.0;

// θ × φ histogram over [−90°, 90°]²; θ wraps onto itself with φ mirrored (n^x = 0 seam).
struct AngleHistogram {
  int bins = 0;
  std::vector<int> counts;
  explicit AngleHistogram(int b) : bins(b), counts(static_cast<std::size_t>(b) * b, 0) {}
  int bin_of(double a) const {
    return std::clamp(static_cast<int>(std::floor((a + M_PI / 2) / M_PI * bins)), 0, bins - 1);
  }
  double centre(int b) const { return (b + 0.5) * M_PI / bins - M_PI / 2; }
  int& at(int t, int p) { return counts[static_cast<std::size_t>(t) * bins + p]; }
  int smoothed(int t, int p) const {
    int sum = 0;
    for (int dt = -1; dt <= 1; ++dt) {
      for (int dp = -1; dp <= 1; ++dp) {
        int tt = t + dt, pp = p + dp;
        if (pp < 0 || pp >= bins) continue;
        if (tt < 0 || tt >= bins) {  // across the seam: θ ± 180°, φ → −φ
          tt = (tt + bins) % bins;
          pp = bins - 1 - pp;
        }
        sum += counts[static_cast<std::size_t>(tt) * bins + pp];
      }
    }
    return sum;
  }
};

// Rows of a rotation that maps `first` onto x̂.
Eigen::Matrix3d frame_with_x_along(const Eigen::Vector3d& first, const Eigen::Vector3d& second) {
  Eigen::Matrix3d r;
  r.row(0) = first.transpose();
  r.row(1) = second.transpose();
  r.row(2) = first.cross(second).transpose();
  return r;
}

}  // namespace

PlaneSet find_planes_psf(const PointGrid& grid, const PsfOptions& o) {
  return find_planes_psf(grid, compute_normals(grid, o.normals), o);
}

PlaneSet find_planes_psf(const PointGrid& grid, const std::vector<Eigen::Vector3f>& normals,
                         const PsfOptions& o) {
  PlaneSet out;
  out.plane_of_point.assign(grid.size(), -1);
  if (grid.size() == 0 || normals.size() != grid.size()) return out;

  // Two working frames with orthogonal poles (§6.3): A has e (the expected floor normal) at
  // θ = φ = 0 and pole u; B has u at θ = φ = 0 and pole v; e, v, u orthonormal.
  const Eigen::Vector3d e = o.expected_floor_normal.normalized();
  Eigen::Vector3d u = e.unitOrthogonal();
  const Eigen::Vector3d v = u.cross(e);
  const std::array<Eigen::Matrix3d, 2> work_from_grid = {frame_with_x_along(e, v),
                                                         frame_with_x_along(u, e)};
  const int bins = std::max(2, static_cast<int>(std::lround(180.0 / o.angle_bin_deg)));
  const double max_phi = o.polar_cap_deg * kDeg;  // |φ| allowed in a frame
  const double cos_window = std::cos(o.peak_window_deg * kDeg);

  std::vector<char> available(grid.size(), 0), voting(grid.size(), 0);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    available[k] = grid.points[k].allFinite();
    voting[k] = available[k] && normals[k].allFinite();
  }

  // Each normal's (θ, φ) bin in both working frames (Eq. 20), once: −1 inside a polar cap.
  std::array<std::vector<std::int32_t>, 2> bin_of;
  for (int f = 0; f < 2; ++f) {
    bin_of[f].assign(grid.size(), -1);
    AngleHistogram layout(bins);
    for (std::size_t k = 0; k < grid.size(); ++k) {
      if (!voting[k]) continue;
      const NormalAngles a = normal_angles(work_from_grid[f] * normals[k].cast<double>());
      if (std::abs(a.phi) > max_phi) continue;
      bin_of[f][k] = layout.bin_of(a.theta) * bins + layout.bin_of(a.phi);
    }
  }

  int rejections = 0;
  while (static_cast<int>(out.planes.size()) < o.max_planes && rejections <= o.max_rejections) {
    // Step 3: the (θ, φ) histograms of the normals still voting.
    std::array<AngleHistogram, 2> hist = {AngleHistogram(bins), AngleHistogram(bins)};
    for (int f = 0; f < 2; ++f) {
      for (std::size_t k = 0; k < grid.size(); ++k) {
        if (voting[k] && bin_of[f][k] >= 0)
          ++hist[f].counts[static_cast<std::size_t>(bin_of[f][k])];
      }
    }
    int best = 0, best_f = 0, best_t = 0, best_p = 0;
    for (int f = 0; f < 2; ++f) {
      for (int t = 0; t < bins; ++t) {
        for (int p = 0; p < bins; ++p) {
          if (const int s = hist[f].smoothed(t, p); s > best) {
            best = s, best_f = f, best_t = t, best_p = p;
          }
        }
      }
    }
    if (best < o.min_votes) break;

    // The peak's direction in Σr, refined by the mean of the normals near it.
    Eigen::Vector3d n0 =
        work_from_grid[best_f].transpose() *
        normal_from_angles(hist[best_f].centre(best_t), hist[best_f].centre(best_p));
    // Candidates once (a wider cone), then mean-shift iterations over them only.
    const double cos_wide = std::cos(std::min(89.0, 1.5 * o.peak_window_deg) * kDeg);
    std::vector<std::size_t> candidates;
    candidates.reserve(grid.size());
    for (std::size_t k = 0; k < grid.size(); ++k) {
      if (voting[k] && std::abs(normals[k].cast<double>().dot(n0)) >= cos_wide) {
        candidates.push_back(k);
      }
    }
    std::vector<std::size_t> support;
    support.reserve(candidates.size());
    for (int it = 0; it < 4; ++it) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      support.clear();
      for (std::size_t k : candidates) {
        const Eigen::Vector3d n = normals[k].cast<double>();
        const double c = n.dot(n0);
        if (std::abs(c) < cos_window) continue;
        sum += c < 0 ? Eigen::Vector3d(-n) : n;
        support.push_back(k);
      }
      if (sum.norm() == 0) break;
      n0 = sum.normalized();
    }
    if (support.empty()) break;

    // Steps 4–5: ρ' (Eq. 27, consistent sign) of the supporting points, in the peak's working
    // frame, and its histogram.
    const Eigen::Vector3d n_work = work_from_grid[best_f] * n0;
    const NormalAngles peak = normal_angles(n_work);
    const Eigen::Vector3d n_peak =
        work_from_grid[best_f].transpose() * normal_from_angles(peak.theta, peak.phi);  // = ±n0
    // Eq. 27 with the consistent sign: (x cos θ − y sin θ) cos φ − z sin φ, trig hoisted.
    const double ct = std::cos(peak.theta), st = std::sin(peak.theta);
    const double cp = std::cos(peak.phi), sp = std::sin(peak.phi);
    const Eigen::Matrix3f work = work_from_grid[best_f].cast<float>();
    std::vector<double> rho(support.size());
    double lo = 1e300, hi = -1e300;
    for (std::size_t s = 0; s < support.size(); ++s) {
      const Eigen::Vector3d x = (work * grid.points[support[s]]).cast<double>();
      rho[s] = (x.x() * ct - x.y() * st) * cp - x.z() * sp;
      lo = std::min(lo, rho[s]);
      hi = std::max(hi, rho[s]);
    }
    const int rho_bins = std::clamp(static_cast<int>((hi - lo) / o.rho_bin) + 1, 1, 1 << 20);
    std::vector<int> rho_hist(rho_bins, 0);
    for (double r : rho) ++rho_hist[std::min(rho_bins - 1, static_cast<int>((r - lo) / o.rho_bin))];
    int best_rho = 0, best_rho_count = -1;
    for (int b = 0; b < rho_bins; ++b) {
      int s = rho_hist[b];
      if (b > 0) s += rho_hist[b - 1];
      if (b + 1 < rho_bins) s += rho_hist[b + 1];
      if (s > best_rho_count) best_rho_count = s, best_rho = b;
    }
    const double rho_peak = lo + (best_rho + 0.5) * o.rho_bin;
    double rho_sum = 0;
    int rho_n = 0;
    for (double r : rho) {
      if (std::abs(r - rho_peak) < o.tolerance) rho_sum += r, ++rho_n;
    }
    const double rho0 = rho_n > 0 ? rho_sum / rho_n : rho_peak;

    // Step 6 + least-squares refinement, then the support test. A peak whose supporting
    // normals in the ρ' band cannot make min_points is rejected without refining.
    std::optional<Plane> plane;
    if (rho_n >= o.support.min_points * o.support.min_agreeing) {
      plane = detail::refine_plane(grid, available, n_peak, rho0, o.tolerance,
                                   o.support.refit_iterations, o.viewpoint);
    }
    if (plane && detail::plane_supported(grid, *plane, normals, o.support)) {
      const int id = static_cast<int>(out.planes.size());
      for (std::size_t k : plane->inliers) {
        available[k] = 0;
        voting[k] = 0;
        out.plane_of_point[k] = id;
      }
      out.planes.push_back(std::move(*plane));
      rejections = 0;
      continue;
    }
    // Not a plane: its votes are spent, so the next peak can show.
    std::size_t removed = 0;
    for (std::size_t s = 0; s < support.size(); ++s) {
      if (std::abs(rho[s] - rho0) < o.tolerance || rho_n == 0) voting[support[s]] = 0, ++removed;
    }
    if (removed == 0) break;
    ++rejections;
  }
  return out;
}

}  // namespace osr::cloud
