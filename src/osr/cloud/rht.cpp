#include "osr/cloud/rht.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <unordered_map>
#include <utility>

#include "osr/core/error.hpp"

namespace osr::cloud {

std::string RhtOptions::validate() const {
  if (auto e = normals.validate(); !e.empty()) return "normals: " + e;
  if (auto e = support.validate(); !e.empty()) return "support: " + e;
  if (!(min_distance > 0 && max_distance > min_distance)) {
    return "need 0 < min_distance < max_distance";
  }
  if (sample_window < 1) return "sample_window must be >= 1";
  if (!(sample_cell > 0)) return "sample_cell must be > 0";
  if (!(tolerance > 0)) return "tolerance must be > 0";
  if (!(angle_bin_deg >= 0.1 && angle_bin_deg <= 30)) return "angle_bin_deg must lie in [0.1, 30]";
  if (!(rho_bin > 0 && rho_max > rho_bin)) return "need 0 < rho_bin < rho_max";
  if (threshold < 1) return "threshold must be >= 1";
  if (max_planes < 0 || trash_max < 0 || max_draws < 0 || max_draws_without_plane < 1) {
    return "max_planes, trash_max, max_draws must be >= 0 and max_draws_without_plane >= 1";
  }
  if (!(min_remaining_fraction >= 0 && min_remaining_fraction < 1)) {
    return "min_remaining_fraction must lie in [0, 1)";
  }
  if (!(expected_floor_normal.norm() > 0)) return "expected_floor_normal must be non-zero";
  if (!viewpoint.allFinite()) return "viewpoint must be finite";
  if (support_normal_stride < 0) return "support_normal_stride must be >= 0 (0: automatic)";
  if (max_support_normals < 1) return "max_support_normals must be >= 1";
  return {};
}

namespace detail {

BallAccumulatorLayout::BallAccumulatorLayout(double angle_bin_rad, double rho_bin_m)
    : angle_bin(angle_bin_rad), rho_bin(rho_bin_m) {
  rings = std::max(1, static_cast<int>(std::lround(M_PI / angle_bin)));
  const double ring_width = M_PI / rings;
  for (int r = 0; r < rings; ++r) {
    const double phi = (r + 0.5) * ring_width;
    cells_in_ring.push_back(
        std::max(1, static_cast<int>(std::lround(2 * M_PI * std::sin(phi) / ring_width))));
  }
}

long long BallAccumulatorLayout::key(const Eigen::Vector3d& n, double rho) const {
  const double phi = std::acos(std::clamp(n.z(), -1.0, 1.0));
  const int ring = std::min(rings - 1, static_cast<int>(phi / M_PI * rings));
  double theta = std::atan2(n.y(), n.x());
  if (theta < 0) theta += 2 * M_PI;
  const int cells = cells_in_ring[ring];
  const int cell = std::min(cells - 1, static_cast<int>(theta / (2 * M_PI) * cells));
  const long long r = static_cast<long long>(rho / rho_bin);
  return (r * rings + ring) * 4096 + cell;
}

int BallAccumulatorLayout::total_angular_cells() const {
  return std::accumulate(cells_in_ring.begin(), cells_in_ring.end(), 0);
}

}  // namespace detail

namespace {

// An accumulator cell: its votes and the sums of their normals and offsets.
struct Cell {
  int votes = 0;
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
  double rho_sum = 0.0;
};

// Uniform draws by multiply-shift on 32-bit halves of one 64-bit word (bias below n / 2^32,
// nil for grids of these sizes), no divisions: a draw in [0, n) from the low half of `half`.
std::size_t scaled(std::uint64_t half, std::uint64_t n) {
  return static_cast<std::size_t>(((half & 0xffffffffu) * n) >> 32);
}

// Step 1: draws from the free points (valid and in no plane yet). p1 is drawn from the whole
// grid and redrawn while it is not free, as long as most of the grid is free; from a list of
// the free points once fewer than 1/8 are. p2 and p3 are drawn near p1 in the grid (§7.4,
// local sampling).
class FreePointSampler {
 public:
  FreePointSampler(const PointGrid& grid, const std::vector<int>& plane_of, int window, double cell,
                   std::mt19937_64& rng)
      : grid_(grid), plane_of_(plane_of), window_(window), rng_(rng) {
    if (grid.height == 1) sort_into_cells(cell);
  }

  bool free(std::size_t k) const { return plane_of_[k] < 0 && grid_.points[k].allFinite(); }

  // To be called when `left` points are free: lists them once fewer than 1/8 are.
  void update(std::size_t left) {
    if (!from_list_ && left * 8 >= grid_.size()) return;
    from_list_ = true;
    remaining_.clear();
    for (std::size_t k = 0; k < grid_.size(); ++k) {
      if (free(k)) remaining_.push_back(k);
    }
  }

  // p1, p2 and p3 of a triple, distinct; false after a few misses.
  bool draw_triple(std::size_t& p1, std::size_t& p2, std::size_t& p3) {
    return draw_first(p1) && draw_near(p1, p2) && draw_near(p1, p3) && p2 != p3;
  }

 private:
  std::size_t below(std::uint64_t n) { return scaled(rng_() >> 32, n); }

  // p1: a free point, or false after a few misses.
  bool draw_first(std::size_t& out_k) {
    if (from_list_) {
      out_k = remaining_[below(remaining_.size())];
      return true;
    }
    for (int attempt = 0; attempt < 32; ++attempt) {
      const std::size_t k = below(grid_.size());
      if (free(k)) {
        out_k = k;
        return true;
      }
    }
    return false;
  }

  // Without a grid: the valid points sorted by their cube of side `cell`, and each point's
  // cube as a range of that order.
  void sort_into_cells(double cell) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
    for (std::size_t k = 0; k < grid_.size(); ++k) {
      const Eigen::Vector3f& p = grid_.points[k];
      if (!p.allFinite()) continue;
      // 21 bits a coordinate: cubes of 0.5 m cover ±500 km (io refuses |x| > 1e6 m anyway).
      std::uint64_t key = 0;
      for (int d = 0; d < 3; ++d) {
        const auto c = static_cast<std::int64_t>(std::floor(p[d] / cell)) + (1 << 20);
        key = (key << 21) |
              (static_cast<std::uint64_t>(std::clamp<std::int64_t>(c, 0, (1 << 21) - 1)));
      }
      keyed.emplace_back(key, static_cast<std::uint32_t>(k));
    }
    std::sort(keyed.begin(), keyed.end());
    order_.resize(keyed.size());
    cell_begin_.assign(grid_.size(), 0);
    cell_end_.assign(grid_.size(), 0);
    for (std::size_t a = 0; a < keyed.size();) {
      std::size_t b = a;
      while (b < keyed.size() && keyed[b].first == keyed[a].first) ++b;
      for (std::size_t q = a; q < b; ++q) {
        order_[q] = keyed[q].second;
        cell_begin_[keyed[q].second] = static_cast<std::uint32_t>(a);
        cell_end_[keyed[q].second] = static_cast<std::uint32_t>(b);
      }
      a = b;
    }
  }

  // A free point of p1's cube (uniform within it); false after a few misses.
  bool draw_in_cell(std::size_t p1, std::size_t& out_k) {
    const std::uint32_t begin = cell_begin_[p1], count = cell_end_[p1] - begin;
    for (int attempt = 0; attempt < 8; ++attempt) {
      const std::size_t k = order_[begin + scaled(rng_(), count)];
      if (k != p1 && free(k)) {
        out_k = k;
        return true;
      }
    }
    return false;
  }

  // A free point near p1 in the grid (the window clipped to the grid, uniform within it), or
  // in its cube without a grid; false after a few misses.
  bool draw_near(std::size_t p1, std::size_t& out_k) {
    if (grid_.height == 1) return draw_in_cell(p1, out_k);
    const int i = static_cast<int>(p1 % grid_.width), j = static_cast<int>(p1 / grid_.width);
    const int i0 = std::max(0, i - window_), j0 = std::max(0, j - window_);
    const std::uint64_t ni_count = std::min(grid_.width - 1, i + window_) - i0 + 1;
    const std::uint64_t nj_count = std::min(grid_.height - 1, j + window_) - j0 + 1;
    for (int attempt = 0; attempt < 8; ++attempt) {
      const std::uint64_t r = rng_();
      const int ni = i0 + static_cast<int>(scaled(r, ni_count));
      const int nj = j0 + static_cast<int>(scaled(r >> 32, nj_count));
      const std::size_t k = grid_.index(ni, nj);
      if (k != p1 && free(k)) {
        out_k = k;
        return true;
      }
    }
    return false;
  }

  const PointGrid& grid_;
  const std::vector<int>& plane_of_;
  int window_;
  std::mt19937_64& rng_;
  bool from_list_ = false;
  std::vector<std::size_t> remaining_;
  std::vector<std::uint32_t> order_, cell_begin_, cell_end_;  // without a grid
};

// A plane in Hesse form about the viewpoint: n·(p − viewpoint) = ρ.
struct PlaneHypothesis {
  Eigen::Vector3d normal;  // unit
  double rho = 0;          // m, ≥ 0
};

// Steps 2–3: the plane through three points, nullopt unless every side lies in [d_min,
// d_max], the points are not nearly collinear and ρ < rho_max.
std::optional<PlaneHypothesis> plane_through(const Eigen::Vector3f& p1, const Eigen::Vector3f& p2,
                                             const Eigen::Vector3f& p3, const RhtOptions& o) {
  const double min_d2 = o.min_distance * o.min_distance, max_d2 = o.max_distance * o.max_distance;
  const Eigen::Vector3d a = p1.cast<double>() - o.viewpoint;
  const Eigen::Vector3d b = p2.cast<double>() - o.viewpoint;
  const Eigen::Vector3d c = p3.cast<double>() - o.viewpoint;
  const double d12 = (a - b).squaredNorm(), d13 = (a - c).squaredNorm(),
               d23 = (b - c).squaredNorm();
  if (d12 < min_d2 || d13 < min_d2 || d23 < min_d2 || d12 > max_d2 || d13 > max_d2 ||
      d23 > max_d2) {
    return std::nullopt;
  }
  Eigen::Vector3d n = (c - b).cross(a - b);
  const double len = n.norm();
  if (!(len > 0.2 * std::sqrt(d12 * d23))) return std::nullopt;  // nearly collinear
  n /= len;
  double rho = n.dot(a);
  if (rho < 0) n = -n, rho = -rho;
  if (rho >= o.rho_max) return std::nullopt;
  return PlaneHypothesis{n, rho};
}

// Step 4: the vote for a hypothesis; returns its cell.
Cell& vote(std::unordered_map<long long, Cell>& accumulator,
           const detail::BallAccumulatorLayout& layout, const PlaneHypothesis& h) {
  Cell& cell = accumulator[layout.key(h.normal, h.rho)];
  ++cell.votes;
  cell.normal_sum += h.normal;
  cell.rho_sum += h.rho;
  return cell;
}

// Steps 4.1–4.3: the plane of a full cell (its mean normal and offset, in Σr), refined by
// least squares over its inliers, if it passes the support test.
std::optional<detail::PlaneFit> plane_of_cell(const Cell& cell, const PointGrid& grid,
                                              const SampledNormals& normals,
                                              const std::vector<int>& plane_of,
                                              const RhtOptions& o) {
  const Eigen::Vector3d n_mean = cell.normal_sum.normalized();
  const double offset_grid = cell.rho_sum / cell.votes + n_mean.dot(o.viewpoint);
  std::optional<detail::PlaneFit> fit = detail::refine_plane(grid, plane_of, n_mean, offset_grid,
                                                             o.tolerance, o.support, o.viewpoint);
  if (!fit || !detail::plane_supported(grid, *fit, normals, plane_of, o.tolerance, o.support)) {
    return std::nullopt;
  }
  return fit;
}

// Where the search stands, for step 5's stop test.
struct Progress {
  std::size_t start = 0;      // valid points at the start
  std::size_t left = 0;       // free points
  int trash = 0;              // rejected candidates in a row
  long long last_accept = 0;  // the draw that found the last plane
};

// Step 5: whether to draw again — within max_draws and max_planes, at most trash_max
// rejections in a row, a plane within max_draws_without_plane draws, three free points and
// min_remaining_fraction of the start left.
bool keep_drawing(const PlaneSet& out, const Progress& p, const RhtOptions& o) {
  return out.draws < o.max_draws && static_cast<int>(out.planes.size()) < o.max_planes &&
         p.trash <= o.trash_max && p.left >= 3 &&
         out.draws - p.last_accept < o.max_draws_without_plane &&
         static_cast<double>(p.left) >= o.min_remaining_fraction * static_cast<double>(p.start);
}

// Step 4.5: the plane's inliers labelled with its index in `out`.
void add_plane(Plane plane, PlaneSet& out) {
  const int id = static_cast<int>(out.planes.size());
  for (std::size_t k : plane.inliers) out.plane_of_point[k] = id;
  out.planes.push_back(std::move(plane));
}

// §7.3: draw a triple near in the grid (steps 1–2), vote for the plane through it (steps 3–4);
// a full cell's plane is refined and, if supported, accepted and its points removed, the
// accumulator reset either way; stop by step 5, or at the floor with floor_only.
PlaneSet rht(const PointGrid& grid, const SampledNormals& normals, const RhtOptions& o,
             std::mt19937_64& rng) {
  PlaneSet out;
  out.plane_of_point.assign(grid.size(), -1);
  if (grid.size() == 0) return out;
  const detail::BallAccumulatorLayout layout(o.angle_bin_deg * M_PI / 180.0, o.rho_bin);
  const double cos_floor = std::cos(o.floor_angle_deg * M_PI / 180.0);
  const Eigen::Vector3d floor_dir = o.expected_floor_normal.normalized();
  FreePointSampler sampler(grid, out.plane_of_point, o.sample_window, o.sample_cell, rng);
  Progress progress;
  progress.start = progress.left = grid.count_valid();
  sampler.update(progress.left);
  std::unordered_map<long long, Cell> accumulator;
  accumulator.reserve(4096);

  while (keep_drawing(out, progress, o)) {
    ++out.draws;
    std::size_t p1 = 0, p2 = 0, p3 = 0;
    if (!sampler.draw_triple(p1, p2, p3)) continue;
    const std::optional<PlaneHypothesis> hypothesis =
        plane_through(grid.points[p1], grid.points[p2], grid.points[p3], o);
    if (!hypothesis) continue;
    const Cell& cell = vote(accumulator, layout, *hypothesis);
    if (cell.votes < o.threshold) continue;
    std::optional<detail::PlaneFit> fit = plane_of_cell(cell, grid, normals, out.plane_of_point, o);
    accumulator.clear();
    if (!fit) {
      ++progress.trash;
      continue;
    }
    progress.trash = 0;
    progress.last_accept = out.draws;
    progress.left -= fit->plane.inliers.size();
    const bool is_floor = std::abs(fit->plane.normal.dot(floor_dir)) >= cos_floor;
    add_plane(std::move(fit->plane), out);
    if (o.floor_only && is_floor) break;
    sampler.update(progress.left);
  }
  return out;
}

}  // namespace

PlaneSet find_planes_rht(const PointGrid& grid, const RhtOptions& o, std::mt19937_64& rng) {
  require_valid(o, "find_planes_rht");
  const int step = lattice_step(grid, o.support_normal_stride, o.max_support_normals);
  return rht(grid, compute_normals_sampled(grid, o.normals, step), o, rng);
}

PlaneSet find_planes_rht(const PointGrid& grid, const std::vector<Eigen::Vector3f>& normals,
                         const RhtOptions& o, std::mt19937_64& rng) {
  require_valid(o, "find_planes_rht");
  OSR_CHECK(normals.size() == grid.size(), "find_planes_rht: one normal per grid point");
  const int step = lattice_step(grid, o.support_normal_stride, o.max_support_normals);
  return rht(grid, sample_normals(grid, normals, step), o, rng);
}

PlaneSet find_planes_rht(const PointGrid& grid, const SampledNormals& support, const RhtOptions& o,
                         std::mt19937_64& rng) {
  require_valid(o, "find_planes_rht");
  for (std::uint32_t k : support.index)
    OSR_CHECK(k < grid.size(), "find_planes_rht: normal off the grid");
  return rht(grid, support, o, rng);
}

}  // namespace osr::cloud
