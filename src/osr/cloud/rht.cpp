#include "osr/cloud/rht.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "osr/core/error.hpp"

namespace osr::cloud {

std::string RhtOptions::validate() const {
  if (auto e = normals.validate(); !e.empty()) return "normals: " + e;
  if (auto e = support.validate(); !e.empty()) return "support: " + e;
  if (!(min_distance > 0 && max_distance > min_distance)) {
    return "need 0 < min_distance < max_distance";
  }
  if (sample_window < 1) return "sample_window must be >= 1";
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

struct Cell {
  int votes = 0;
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
  double rho_sum = 0.0;
};

PlaneSet rht(const PointGrid& grid, const SampledNormals& normals, const RhtOptions& o,
             std::mt19937_64& rng) {
  PlaneSet out;
  out.plane_of_point.assign(grid.size(), -1);
  if (grid.size() == 0) return out;
  std::vector<int>& plane_of = out.plane_of_point;
  const detail::BallAccumulatorLayout layout(o.angle_bin_deg * M_PI / 180.0, o.rho_bin);
  const double min_d2 = o.min_distance * o.min_distance, max_d2 = o.max_distance * o.max_distance;
  const double cos_floor = std::cos(o.floor_angle_deg * M_PI / 180.0);
  const Eigen::Vector3d floor_dir = o.expected_floor_normal.normalized();

  // A point is free while it is valid and in no plane yet.
  const auto free = [&](std::size_t k) { return plane_of[k] < 0 && grid.points[k].allFinite(); };
  const std::size_t start = grid.count_valid();
  std::size_t left = start;  // free points
  // p1 is drawn from the whole grid and redrawn while it is not free, as long as most of the
  // grid is free; from a list of the free points once fewer than 1/8 are.
  std::vector<std::size_t> remaining;
  bool from_list = false;
  const auto update_list = [&] {
    if (!from_list && left * 8 >= grid.size()) return;
    from_list = true;
    remaining.clear();
    for (std::size_t k = 0; k < grid.size(); ++k) {
      if (free(k)) remaining.push_back(k);
    }
  };
  update_list();
  std::unordered_map<long long, Cell> accumulator;
  accumulator.reserve(4096);
  int trash = 0;
  long long last_accept = 0;
  // Uniform draws by multiply-shift on 32-bit halves of one 64-bit word (bias below n / 2^32,
  // nil for grids of these sizes), no divisions.
  const auto scaled = [](std::uint64_t half, std::uint64_t n) {
    return static_cast<std::size_t>(((half & 0xffffffffu) * n) >> 32);
  };
  const auto below = [&](std::uint64_t n) { return scaled(rng() >> 32, n); };

  // A free point near p1 in the grid (the window clipped to the grid, uniform within it);
  // false after a few misses.
  auto draw_near = [&](std::size_t p1, std::size_t& out_k) {
    const int i = static_cast<int>(p1 % grid.width), j = static_cast<int>(p1 / grid.width);
    const int i0 = std::max(0, i - o.sample_window), j0 = std::max(0, j - o.sample_window);
    const std::uint64_t ni_count = std::min(grid.width - 1, i + o.sample_window) - i0 + 1;
    const std::uint64_t nj_count = std::min(grid.height - 1, j + o.sample_window) - j0 + 1;
    for (int attempt = 0; attempt < 8; ++attempt) {
      const std::uint64_t r = rng();
      const int ni = i0 + static_cast<int>(scaled(r, ni_count));
      const int nj = j0 + static_cast<int>(scaled(r >> 32, nj_count));
      const std::size_t k = grid.index(ni, nj);
      if (k != p1 && free(k)) {
        out_k = k;
        return true;
      }
    }
    return false;
  };
  // p1: a free point, or false after a few misses.
  auto draw_first = [&](std::size_t& out_k) {
    if (from_list) {
      out_k = remaining[below(remaining.size())];
      return true;
    }
    for (int attempt = 0; attempt < 32; ++attempt) {
      const std::size_t k = below(grid.size());
      if (free(k)) {
        out_k = k;
        return true;
      }
    }
    return false;
  };

  while (out.draws < o.max_draws && static_cast<int>(out.planes.size()) < o.max_planes &&
         trash <= o.trash_max && left >= 3 && out.draws - last_accept < o.max_draws_without_plane &&
         static_cast<double>(left) >= o.min_remaining_fraction * static_cast<double>(start)) {
    ++out.draws;
    // Steps 1–2: a triple, p2 and p3 near p1, with every side in [d_min, d_max].
    std::size_t p1 = 0, p2 = 0, p3 = 0;
    if (!draw_first(p1) || !draw_near(p1, p2) || !draw_near(p1, p3) || p2 == p3) continue;
    const Eigen::Vector3d a = grid.points[p1].cast<double>() - o.viewpoint;
    const Eigen::Vector3d b = grid.points[p2].cast<double>() - o.viewpoint;
    const Eigen::Vector3d c = grid.points[p3].cast<double>() - o.viewpoint;
    const double d12 = (a - b).squaredNorm(), d13 = (a - c).squaredNorm(),
                 d23 = (b - c).squaredNorm();
    if (d12 < min_d2 || d13 < min_d2 || d23 < min_d2 || d12 > max_d2 || d13 > max_d2 ||
        d23 > max_d2) {
      continue;
    }
    // Step 3: the plane through them, ρ ≥ 0 (Hesse form about the viewpoint).
    Eigen::Vector3d n = (c - b).cross(a - b);
    const double len = n.norm();
    if (!(len > 0.2 * std::sqrt(d12 * d23))) continue;  // nearly collinear
    n /= len;
    double rho = n.dot(a);
    if (rho < 0) n = -n, rho = -rho;
    if (rho >= o.rho_max) continue;
    // Step 4: vote; a full cell is a candidate.
    Cell& cell = accumulator[layout.key(n, rho)];
    ++cell.votes;
    cell.normal_sum += n;
    cell.rho_sum += rho;
    if (cell.votes < o.threshold) continue;

    const Eigen::Vector3d n_mean = cell.normal_sum.normalized();
    const double offset_grid = cell.rho_sum / cell.votes + n_mean.dot(o.viewpoint);
    accumulator.clear();
    std::optional<detail::PlaneFit> fit = detail::refine_plane(grid, plane_of, n_mean, offset_grid,
                                                               o.tolerance, o.support, o.viewpoint);
    if (!fit || !detail::plane_supported(grid, *fit, normals, plane_of, o.tolerance, o.support)) {
      ++trash;
      continue;
    }
    trash = 0;
    last_accept = out.draws;
    const int id = static_cast<int>(out.planes.size());
    for (std::size_t k : fit->plane.inliers) plane_of[k] = id;
    left -= fit->plane.inliers.size();
    const bool is_floor = std::abs(fit->plane.normal.dot(floor_dir)) >= cos_floor;
    out.planes.push_back(std::move(fit->plane));
    if (o.floor_only && is_floor) break;
    update_list();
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

}  // namespace osr::cloud
