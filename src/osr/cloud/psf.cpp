#include "osr/cloud/psf.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "osr/core/error.hpp"
#include "osr/core/units.hpp"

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

// Two working frames with orthogonal poles (§6.3 "Singular directions"): A has e (the
// expected floor normal) at θ = φ = 0 and pole u; B has u at θ = φ = 0 and pole v; e, v, u
// orthonormal.
std::array<Eigen::Matrix3d, 2> working_frames(const Eigen::Vector3d& expected_floor_normal) {
  const Eigen::Vector3d e = expected_floor_normal.normalized();
  Eigen::Vector3d u = e.unitOrthogonal();
  const Eigen::Vector3d v = u.cross(e);
  return {frame_with_x_along(e, v), frame_with_x_along(u, e)};
}

// Step 2 (Eq. 20): each voting normal's (θ, φ) bin in both working frames, once; −1 inside a
// polar cap (|φ| > max_phi, rad). The angles by a polynomial atan2 (error 0.001°, bins of
// 1–2°).
std::array<std::vector<std::int32_t>, 2> angle_bins_in_frames(
    const SampledNormals& voters, const std::array<Eigen::Matrix3d, 2>& work_from_grid, int bins,
    double max_phi) {
  const std::size_t nv = voters.size();
  std::array<std::vector<std::int32_t>, 2> bin_of;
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
  return bin_of;
}

// The highest smoothed (θ, φ) bin over both working frames.
struct AnglePeak {
  int votes = 0;  // its 3×3 box sum, votes
  int frame = 0;  // 0: A, 1: B
  int theta_bin = 0, phi_bin = 0;
};

// Step 3: the (θ, φ) histograms of the normals still voting, smoothed, and their peak.
AnglePeak angle_histogram_peak(std::array<AngleHistogram, 2>& hist,
                               const std::array<std::vector<std::int32_t>, 2>& bin_of,
                               const std::vector<char>& voting) {
  AnglePeak best;
  for (int f = 0; f < 2; ++f) {
    std::fill(hist[f].counts.begin(), hist[f].counts.end(), 0);
    for (std::size_t s = 0; s < voting.size(); ++s) {
      if (voting[s] && bin_of[f][s] >= 0) ++hist[f].counts[static_cast<std::size_t>(bin_of[f][s])];
    }
    const std::size_t peak = hist[f].box_filter();
    if (hist[f].smooth[peak] > best.votes) {
      best.votes = hist[f].smooth[peak], best.frame = f;
      best.theta_bin = static_cast<int>(peak) / hist[f].bins;
      best.phi_bin = static_cast<int>(peak) % hist[f].bins;
    }
  }
  return best;
}

// Buffers one peak's stages fill, kept across peaks.
struct PeakScratch {
  std::vector<std::size_t> candidates;  // voters within the wide cone about the peak
  std::vector<Eigen::Vector3f> candidate_normals;
  std::vector<std::size_t> support;  // voters within peak_window_deg of the refined peak
  std::vector<double> rho;           // m: ρ' of each supporting normal's point
  std::vector<int> rho_hist;
  explicit PeakScratch(std::size_t voters) {
    candidates.reserve(voters);
    candidate_normals.reserve(voters);
    support.reserve(voters);
    rho.reserve(voters);
  }
};

// The peak's direction n0 (Σr) refined by mean shift: n0 ← the mean of the voting normals
// within peak_window_deg, each flipped onto n0's side (weights 0 or ±1 rather than branches),
// over candidates taken once in a wider cone. Fills s.support with the voters within the
// window of the result.
Eigen::Vector3d mean_shift_peak(Eigen::Vector3d n0, const SampledNormals& voters,
                                const std::vector<char>& voting, const PsfOptions& o,
                                PeakScratch& s) {
  const float cos_wide =
      static_cast<float>(std::cos(std::min(89.0, 1.5 * o.peak_window_deg) * kDeg));
  s.candidates.clear();
  s.candidate_normals.clear();
  {
    const Eigen::Vector3f n0f = n0.cast<float>();
    for (std::size_t v = 0; v < voters.size(); ++v) {
      if (voting[v] && std::abs(voters.normal[v].dot(n0f)) >= cos_wide) {
        s.candidates.push_back(v);
        s.candidate_normals.push_back(voters.normal[v]);
      }
    }
  }
  const float cos_window_f = static_cast<float>(std::cos(o.peak_window_deg * kDeg));
  for (int it = 0; it < 4; ++it) {
    float sx = 0, sy = 0, sz = 0;
    const Eigen::Vector3f n0f = n0.cast<float>();
    for (const Eigen::Vector3f& n : s.candidate_normals) {
      const float c = n.dot(n0f);
      const float w = std::abs(c) >= cos_window_f ? std::copysign(1.0f, c) : 0.0f;
      sx += w * n.x(), sy += w * n.y(), sz += w * n.z();
    }
    const Eigen::Vector3d sum(sx, sy, sz);
    if (sum.norm() == 0) break;
    n0 = sum.normalized();
  }
  s.support.clear();
  const Eigen::Vector3f n0f = n0.cast<float>();
  for (std::size_t c = 0; c < s.candidates.size(); ++c) {
    if (std::abs(s.candidate_normals[c].dot(n0f)) >= cos_window_f) {
      s.support.push_back(s.candidates[c]);
    }
  }
  return n0;
}

// A plane hypothesis from the two histograms.
struct OffsetPeak {
  Eigen::Vector3d normal;  // Σr, unit: rebuilt from the peak's (θ, φ), = ±n0
  double rho = 0;          // m: the mean ρ' within the tolerance of the ρ' peak (else the peak)
  int inliers = 0;         // supporting normals within the tolerance of the ρ' peak
};

// Steps 4–5: ρ' (Eq. 27, consistent sign) of the supporting points in the peak's working
// frame into s.rho, its histogram (smoothed by 3 bins) and its peak.
OffsetPeak offset_peak(const PointGrid& grid, const SampledNormals& voters,
                       const Eigen::Matrix3d& work_from_grid, const Eigen::Vector3d& n0,
                       const PsfOptions& o, PeakScratch& s) {
  const Eigen::Vector3d n_work = work_from_grid * n0;
  const NormalAngles angles = normal_angles(n_work);
  OffsetPeak out;
  out.normal = work_from_grid.transpose() * normal_from_angles(angles.theta, angles.phi);
  // Eq. 27 with the consistent sign: (x cos θ − y sin θ) cos φ − z sin φ, trig hoisted.
  const double ct = std::cos(angles.theta), st = std::sin(angles.theta);
  const double cp = std::cos(angles.phi), sp = std::sin(angles.phi);
  const Eigen::Matrix3f work = work_from_grid.cast<float>();
  s.rho.resize(s.support.size());
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < s.support.size(); ++k) {
    const Eigen::Vector3d x = (work * grid.points[voters.index[s.support[k]]]).cast<double>();
    s.rho[k] = (x.x() * ct - x.y() * st) * cp - x.z() * sp;
    lo = std::min(lo, s.rho[k]);
    hi = std::max(hi, s.rho[k]);
  }
  const int rho_bins = std::clamp(static_cast<int>((hi - lo) / o.rho_bin) + 1, 1, 1 << 20);
  s.rho_hist.assign(static_cast<std::size_t>(rho_bins), 0);
  for (double r : s.rho) {
    ++s.rho_hist[std::min(rho_bins - 1, static_cast<int>((r - lo) / o.rho_bin))];
  }
  int best_rho = 0, best_rho_count = -1;
  for (int b = 0; b < rho_bins; ++b) {
    int sum = s.rho_hist[b];
    if (b > 0) sum += s.rho_hist[b - 1];
    if (b + 1 < rho_bins) sum += s.rho_hist[b + 1];
    if (sum > best_rho_count) best_rho_count = sum, best_rho = b;
  }
  const double rho_peak = lo + (best_rho + 0.5) * o.rho_bin;
  double rho_sum = 0;
  for (double r : s.rho) {
    if (std::abs(r - rho_peak) < o.tolerance) rho_sum += r, ++out.inliers;
  }
  out.rho = out.inliers > 0 ? rho_sum / out.inliers : rho_peak;
  return out;
}

// Step 6 and the least-squares refinement: the plane through the hypothesis' inliers, if it
// passes the support test. A hypothesis whose inliers (each standing for per_vote grid
// points) cannot make min_points is rejected without refining.
std::optional<detail::PlaneFit> supported_plane(const PointGrid& grid, const SampledNormals& voters,
                                                const std::vector<int>& plane_of_point,
                                                const OffsetPeak& peak, double per_vote,
                                                const PsfOptions& o) {
  if (!(peak.inliers * per_vote >= o.support.min_points * o.support.min_agreeing)) {
    return std::nullopt;
  }
  std::optional<detail::PlaneFit> fit = detail::refine_plane(
      grid, plane_of_point, peak.normal, peak.rho, o.tolerance, o.support, o.viewpoint);
  if (fit && !detail::plane_supported(grid, *fit, voters, plane_of_point, o.tolerance, o.support)) {
    return std::nullopt;
  }
  return fit;
}

// Adds the plane to `out` (its inliers labelled with its index) and stops the voting of the
// normals at its points.
void accept_plane(Plane plane, const SampledNormals& voters, PlaneSet& out,
                  std::vector<char>& voting) {
  const int id = static_cast<int>(out.planes.size());
  for (std::size_t k : plane.inliers) out.plane_of_point[k] = id;
  for (std::size_t v = 0; v < voters.size(); ++v) {
    if (out.plane_of_point[voters.index[v]] >= 0) voting[v] = 0;
  }
  out.planes.push_back(std::move(plane));
}

// Not a plane: its votes are spent, so the next peak can show — the supporting normals within
// the tolerance of ρ (all of them when the ρ' peak had none). Returns how many.
std::size_t spend_votes(const PeakScratch& s, const OffsetPeak& peak, const PsfOptions& o,
                        std::vector<char>& voting) {
  std::size_t removed = 0;
  for (std::size_t k = 0; k < s.support.size(); ++k) {
    if (std::abs(s.rho[k] - peak.rho) < o.tolerance || peak.inliers == 0) {
      voting[s.support[k]] = 0, ++removed;
    }
  }
  return removed;
}

// §6.2: the normals' bins once (steps 1–2), then peak after peak: the (θ, φ) peak (step 3),
// refined by mean shift, the ρ' peak of its supporting points (steps 4–5), the plane's inliers
// and least-squares refit (step 6); accepted planes stop their normals voting, rejected peaks
// spend their votes.
PlaneSet psf(const PointGrid& grid, const SampledNormals& voters, const PsfOptions& o) {
  PlaneSet out;
  out.plane_of_point.assign(grid.size(), -1);
  if (grid.size() == 0) return out;

  const std::array<Eigen::Matrix3d, 2> work_from_grid = working_frames(o.expected_floor_normal);
  const int bins = std::max(2, static_cast<int>(std::lround(180.0 / o.angle_bin_deg)));
  const double per_vote = voters.points_per_normal;  // grid points a vote stands for
  const std::array<std::vector<std::int32_t>, 2> bin_of =
      angle_bins_in_frames(voters, work_from_grid, bins, o.polar_cap_deg * kDeg);
  std::array<AngleHistogram, 2> hist = {AngleHistogram(bins), AngleHistogram(bins)};
  std::vector<char> voting(voters.size(), 1);
  PeakScratch scratch(voters.size());
  int rejections = 0;
  while (static_cast<int>(out.planes.size()) < o.max_planes && rejections <= o.max_rejections) {
    const AnglePeak angle_peak = angle_histogram_peak(hist, bin_of, voting);
    if (angle_peak.votes * per_vote < o.min_votes) break;
    const AngleHistogram& h = hist[angle_peak.frame];
    const Eigen::Vector3d n0 = mean_shift_peak(
        work_from_grid[angle_peak.frame].transpose() *
            normal_from_angles(h.centre(angle_peak.theta_bin), h.centre(angle_peak.phi_bin)),
        voters, voting, o, scratch);
    if (scratch.support.empty()) break;
    const OffsetPeak peak =
        offset_peak(grid, voters, work_from_grid[angle_peak.frame], n0, o, scratch);
    if (auto fit = supported_plane(grid, voters, out.plane_of_point, peak, per_vote, o)) {
      accept_plane(std::move(fit->plane), voters, out, voting);
      rejections = 0;
      continue;
    }
    if (spend_votes(scratch, peak, o, voting) == 0) break;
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

PlaneSet find_planes_psf(const PointGrid& grid, const SampledNormals& voters, const PsfOptions& o) {
  require_valid(o, "find_planes_psf");
  for (std::uint32_t k : voters.index)
    OSR_CHECK(k < grid.size(), "find_planes_psf: voter off the grid");
  return psf(grid, voters, o);
}

}  // namespace osr::cloud
