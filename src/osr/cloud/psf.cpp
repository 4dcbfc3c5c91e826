#include "osr/cloud/psf.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "osr/core/error.hpp"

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
  if (vote_stride < 0) return "vote_stride must be >= 0 (0: automatic)";
  if (max_voters < 1) return "max_voters must be >= 1";
  return {};
}

namespace {

constexpr double kDeg = M_PI / 180.0;

// θ × φ histogram over [−90°, 90°]²; θ wraps onto itself with φ mirrored (n^x = 0 seam).
struct AngleHistogram {
  int bins = 0;
  std::vector<int> counts, row_sum, smooth;
  explicit AngleHistogram(int b)
      : bins(b),
        counts(static_cast<std::size_t>(b) * b, 0),
        row_sum(counts.size(), 0),
        smooth(counts.size(), 0) {}
  int bin_of(double a) const {
    return std::clamp(static_cast<int>(std::floor((a + M_PI / 2) / M_PI * bins)), 0, bins - 1);
  }
  double centre(int b) const { return (b + 0.5) * M_PI / bins - M_PI / 2; }
  // The 3×3 box sums of the counts into `smooth` (separably: along φ, then along θ, across
  // the seam θ ± 180° with φ → −φ); returns the index of the largest.
  std::size_t box_filter() {
    const auto at = [this](int t, int p) { return static_cast<std::size_t>(t) * bins + p; };
    for (int t = 0; t < bins; ++t) {
      for (int p = 0; p < bins; ++p) {
        int s = counts[at(t, p)];
        if (p > 0) s += counts[at(t, p - 1)];
        if (p + 1 < bins) s += counts[at(t, p + 1)];
        row_sum[at(t, p)] = s;
      }
    }
    std::size_t best = 0;
    for (int t = 0; t < bins; ++t) {
      for (int p = 0; p < bins; ++p) {
        int s = row_sum[at(t, p)];
        s += t > 0 ? row_sum[at(t - 1, p)] : row_sum[at(bins - 1, bins - 1 - p)];
        s += t + 1 < bins ? row_sum[at(t + 1, p)] : row_sum[at(0, bins - 1 - p)];
        smooth[at(t, p)] = s;
        if (s > smooth[best]) best = at(t, p);
      }
    }
    return best;
  }
};

}  // namespace

namespace detail {

void angle_bins(const float* __restrict xs, const float* __restrict ys, const float* __restrict zs,
                const float* __restrict hs, std::size_t count, int bins, float max_phi,
                std::int32_t* __restrict out) {
  const float to_bin = static_cast<float>(bins / M_PI), top = static_cast<float>(bins) - 0.5f;
  for (std::size_t s = 0; s < count; ++s) {
    const float theta = -fast_atan2(ys[s], xs[s]);
    const float phi = -fast_atan2(zs[s], hs[s]);
    const auto bt =
        static_cast<std::int32_t>(std::min(top, std::max(0.0f, (theta + 1.57079637f) * to_bin)));
    const auto bp =
        static_cast<std::int32_t>(std::min(top, std::max(0.0f, (phi + 1.57079637f) * to_bin)));
    const auto capped = static_cast<std::int32_t>(std::abs(phi) > max_phi);
    out[s] = (bt * bins + bp) * (1 - capped) - capped;
  }
}

}  // namespace detail

namespace {

// Rows of a rotation that maps `first` onto x̂.
Eigen::Matrix3d frame_with_x_along(const Eigen::Vector3d& first, const Eigen::Vector3d& second) {
  Eigen::Matrix3d r;
  r.row(0) = first.transpose();
  r.row(1) = second.transpose();
  r.row(2) = first.cross(second).transpose();
  return r;
}

PlaneSet psf(const PointGrid& grid, const SampledNormals& voters, const PsfOptions& o) {
  PlaneSet out;
  out.plane_of_point.assign(grid.size(), -1);
  if (grid.size() == 0) return out;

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
  const double per_vote =
      static_cast<double>(voters.step) * voters.step;  // points a vote stands for

  // Each voting normal's (θ, φ) bin in both working frames (Eq. 20), once: −1 inside a polar
  // cap. The angles by a polynomial atan2 (error 0.001°, bins of 1–2°).
  const std::size_t nv = voters.size();
  std::vector<char> voting(nv, 1);
  std::array<std::vector<std::int32_t>, 2> bin_of;
  std::array<AngleHistogram, 2> hist = {AngleHistogram(bins), AngleHistogram(bins)};
  // Components in a working frame, flipped to n^x ≥ 0, as arrays (the angle loop vectorises).
  std::vector<float> xs(nv), ys(nv), zs(nv), hs(nv);
  for (int f = 0; f < 2; ++f) {
    const Eigen::Matrix3f work = work_from_grid[f].cast<float>();
    for (std::size_t s = 0; s < nv; ++s) {
      Eigen::Vector3f n = work * voters.normal[s];
      n *= std::copysign(1.0f, n.x());
      xs[s] = n.x(), ys[s] = n.y(), zs[s] = n.z();
    }
    const auto nvi = static_cast<Eigen::Index>(nv);
    Eigen::Map<Eigen::ArrayXf>(hs.data(), nvi) =
        (Eigen::Map<Eigen::ArrayXf>(xs.data(), nvi).square() +
         Eigen::Map<Eigen::ArrayXf>(ys.data(), nvi).square())
            .sqrt();
    bin_of[f].resize(nv);
    detail::angle_bins(xs.data(), ys.data(), zs.data(), hs.data(), nv, bins,
                       static_cast<float>(max_phi), bin_of[f].data());
  }

  std::vector<std::size_t> candidates, support;
  std::vector<Eigen::Vector3f> candidate_normals;
  candidates.reserve(nv);
  candidate_normals.reserve(nv);
  support.reserve(nv);
  std::vector<double> rho;
  rho.reserve(nv);
  std::vector<int> rho_hist;
  int rejections = 0;
  while (static_cast<int>(out.planes.size()) < o.max_planes && rejections <= o.max_rejections) {
    // Step 3: the (θ, φ) histograms of the normals still voting, smoothed, and their peak.
    int best = 0, best_f = 0, best_t = 0, best_p = 0;
    for (int f = 0; f < 2; ++f) {
      std::fill(hist[f].counts.begin(), hist[f].counts.end(), 0);
      for (std::size_t s = 0; s < nv; ++s) {
        if (voting[s] && bin_of[f][s] >= 0)
          ++hist[f].counts[static_cast<std::size_t>(bin_of[f][s])];
      }
      const std::size_t peak = hist[f].box_filter();
      if (hist[f].smooth[peak] > best) {
        best = hist[f].smooth[peak], best_f = f;
        best_t = static_cast<int>(peak) / bins, best_p = static_cast<int>(peak) % bins;
      }
    }
    if (best * per_vote < o.min_votes) break;

    // The peak's direction in Σr, refined by the mean of the normals near it.
    Eigen::Vector3d n0 =
        work_from_grid[best_f].transpose() *
        normal_from_angles(hist[best_f].centre(best_t), hist[best_f].centre(best_p));
    // Candidates once (a wider cone), then mean-shift iterations over them only.
    const float cos_wide =
        static_cast<float>(std::cos(std::min(89.0, 1.5 * o.peak_window_deg) * kDeg));
    candidates.clear();
    candidate_normals.clear();
    {
      const Eigen::Vector3f n0f = n0.cast<float>();
      for (std::size_t s = 0; s < nv; ++s) {
        if (voting[s] && std::abs(voters.normal[s].dot(n0f)) >= cos_wide) {
          candidates.push_back(s);
          candidate_normals.push_back(voters.normal[s]);
        }
      }
    }
    // Mean shift: n0 ← the mean of the candidates within the window, each flipped onto n0's
    // side; weights 0 or ±1 rather than branches.
    const float cos_window_f = static_cast<float>(cos_window);
    for (int it = 0; it < 4; ++it) {
      float sx = 0, sy = 0, sz = 0;
      const Eigen::Vector3f n0f = n0.cast<float>();
      for (const Eigen::Vector3f& n : candidate_normals) {
        const float c = n.dot(n0f);
        const float w = std::abs(c) >= cos_window_f ? std::copysign(1.0f, c) : 0.0f;
        sx += w * n.x(), sy += w * n.y(), sz += w * n.z();
      }
      const Eigen::Vector3d sum(sx, sy, sz);
      if (sum.norm() == 0) break;
      n0 = sum.normalized();
    }
    support.clear();
    {
      const Eigen::Vector3f n0f = n0.cast<float>();
      for (std::size_t c = 0; c < candidates.size(); ++c) {
        if (std::abs(candidate_normals[c].dot(n0f)) >= cos_window_f) {
          support.push_back(candidates[c]);
        }
      }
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
    rho.resize(support.size());
    double lo = 1e300, hi = -1e300;
    for (std::size_t s = 0; s < support.size(); ++s) {
      const Eigen::Vector3d x = (work * grid.points[voters.index[support[s]]]).cast<double>();
      rho[s] = (x.x() * ct - x.y() * st) * cp - x.z() * sp;
      lo = std::min(lo, rho[s]);
      hi = std::max(hi, rho[s]);
    }
    const int rho_bins = std::clamp(static_cast<int>((hi - lo) / o.rho_bin) + 1, 1, 1 << 20);
    rho_hist.assign(static_cast<std::size_t>(rho_bins), 0);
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
    // normals in the ρ' band (each standing for per_vote grid points) cannot make min_points
    // is rejected without refining.
    std::optional<detail::PlaneFit> fit;
    if (rho_n * per_vote >= o.support.min_points * o.support.min_agreeing) {
      fit = detail::refine_plane(grid, out.plane_of_point, n_peak, rho0, o.tolerance, o.support,
                                 o.viewpoint);
    }
    if (fit &&
        detail::plane_supported(grid, *fit, voters, out.plane_of_point, o.tolerance, o.support)) {
      const int id = static_cast<int>(out.planes.size());
      for (std::size_t k : fit->plane.inliers) out.plane_of_point[k] = id;
      for (std::size_t s = 0; s < nv; ++s) {
        if (out.plane_of_point[voters.index[s]] >= 0) voting[s] = 0;
      }
      out.planes.push_back(std::move(fit->plane));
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

}  // namespace

PlaneSet find_planes_psf(const PointGrid& grid, const PsfOptions& o) {
  require_valid(o, "find_planes_psf");
  const int step = lattice_step(grid, o.vote_stride, o.max_voters);
  return psf(grid, compute_normals_sampled(grid, o.normals, step), o);
}

PlaneSet find_planes_psf(const PointGrid& grid, const std::vector<Eigen::Vector3f>& normals,
                         const PsfOptions& o) {
  require_valid(o, "find_planes_psf");
  OSR_CHECK(normals.size() == grid.size(), "find_planes_psf: one normal per grid point");
  const int step = lattice_step(grid, o.vote_stride, o.max_voters);
  return psf(grid, sample_normals(grid, normals, step), o);
}

}  // namespace osr::cloud
