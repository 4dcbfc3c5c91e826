#include "osr/cloud/segmentation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include "osr/core/error.hpp"

namespace osr::cloud {

std::string SegmentOptions::validate() const {
  if (window < 1) return "window must be >= 1";
  if (!(max_gap > 0) || !(gap_per_metre >= 0)) return "need max_gap > 0, gap_per_metre >= 0";
  if (min_points < 1) return "min_points must be >= 1";
  if (!(merge_gap >= 0 && merge_max_extent >= 0 && merge_off_axis >= 0))
    return "need merge_gap, merge_max_extent, merge_off_axis >= 0";
  if (!(min_extent >= 0 && max_extent > min_extent)) return "need 0 <= min_extent < max_extent";
  return {};
}

std::vector<std::vector<std::size_t>> segment_objects(const PointGrid& grid,
                                                      const std::vector<char>& use,
                                                      const Eigen::Vector3d& viewpoint,
                                                      const SegmentOptions& o) {
  require_valid(o, "segment_objects");
  OSR_CHECK(use.size() == grid.size(), "segment_objects: one use flag per grid point");
  std::vector<std::vector<std::size_t>> objects;
  std::vector<std::vector<std::size_t>> pieces;
  std::vector<char> seen(grid.size(), 0);
  const Eigen::Vector3f view = viewpoint.cast<float>();
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < grid.size(); ++seed) {
    if (seen[seed] || !use[seed] || !grid.points[seed].allFinite()) continue;
    std::vector<std::size_t> component;
    stack.assign(1, seed);
    seen[seed] = 1;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      component.push_back(k);
      const int i = static_cast<int>(k % grid.width), j = static_cast<int>(k / grid.width);
      for (int dj = -o.window; dj <= o.window; ++dj) {
        for (int di = -o.window; di <= o.window; ++di) {
          const int ni = i + di, nj = j + dj;
          if (ni < 0 || nj < 0 || ni >= grid.width || nj >= grid.height) continue;
          const std::size_t q = grid.index(ni, nj);
          if (seen[q] || !use[q] || !grid.points[q].allFinite()) continue;
          const float gap =
              static_cast<float>(o.max_gap + o.gap_per_metre * (grid.points[k] - view).norm());
          if ((grid.points[q] - grid.points[k]).squaredNorm() > gap * gap) continue;
          seen[q] = 1;
          stack.push_back(q);
        }
      }
    }
    pieces.push_back(std::move(component));
  }
  // Bounding boxes; pieces that could be part of an object join their near neighbours.
  const std::size_t n = pieces.size();
  std::vector<Eigen::Vector3f> lo(n), hi(n);
  for (std::size_t c = 0; c < n; ++c) {
    lo[c] = hi[c] = grid.points[pieces[c][0]];
    for (std::size_t k : pieces[c]) {
      lo[c] = lo[c].cwiseMin(grid.points[k]);
      hi[c] = hi[c].cwiseMax(grid.points[k]);
    }
  }
  const auto gap_between = [&](std::size_t a, std::size_t b) {
    const float box = (lo[b] - hi[a]).cwiseMax(lo[a] - hi[b]).cwiseMax(0.0f).norm();
    if (box > o.merge_gap) return box;
    float best = std::numeric_limits<float>::max();
    for (std::size_t p : pieces[a]) {
      for (std::size_t q : pieces[b]) {
        best = std::min(best, (grid.points[p] - grid.points[q]).squaredNorm());
      }
    }
    return std::sqrt(best);
  };
  const auto centroid = [&](const std::vector<std::size_t>& piece) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::size_t k : piece) c += grid.points[k].cast<double>();
    return Eigen::Vector3d(c / static_cast<double>(piece.size()));
  };
  const auto principal_axis = [&](const std::vector<std::size_t>& piece) {
    const Eigen::Vector3d c = centroid(piece);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t k : piece) {
      const Eigen::Vector3d d = grid.points[k].cast<double>() - c;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    return std::pair<Eigen::Vector3d, Eigen::Vector3d>(c, eig.eigenvectors().col(2));
  };
  std::vector<std::tuple<float, std::size_t, std::size_t>> near;
  for (std::size_t a = 0; a < n; ++a) {
    if ((hi[a] - lo[a]).norm() > o.merge_max_extent) continue;
    for (std::size_t b = a + 1; b < n; ++b) {
      if ((hi[b] - lo[b]).norm() > o.merge_max_extent) continue;
      const float g = gap_between(a, b);
      if (g <= o.merge_gap) near.emplace_back(g, a, b);
    }
  }
  std::sort(near.begin(), near.end());
  std::vector<std::size_t> root(n);
  std::iota(root.begin(), root.end(), std::size_t{0});
  const auto find = [&](std::size_t c) {
    while (root[c] != c) c = root[c] = root[root[c]];
    return c;
  };
  for (const auto& [g, a0, b0] : near) {
    const std::size_t a = find(a0), b = find(b0);
    if (a == b) continue;
    const Eigen::Vector3f l = lo[a].cwiseMin(lo[b]), h = hi[a].cwiseMax(hi[b]);
    if ((h - l).norm() > o.merge_max_extent) continue;
    // The smaller piece must lie on the larger one's axis (a cap beyond its body), not beside
    // it (a foot beside a standing bottle).
    const bool a_larger = pieces[a].size() >= pieces[b].size();
    const Eigen::Vector3d small_centre = centroid(pieces[a_larger ? b : a]);
    const auto [centre, axis] = principal_axis(pieces[a_larger ? a : b]);
    const Eigen::Vector3d off = small_centre - centre;
    if ((off - axis * off.dot(axis)).norm() > o.merge_off_axis) continue;
    root[b] = a;
    lo[a] = l;
    hi[a] = h;
    pieces[a].insert(pieces[a].end(), pieces[b].begin(), pieces[b].end());
    pieces[b].clear();
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (find(c) != c) continue;
    std::vector<std::size_t>& component = pieces[c];
    if (component.size() < static_cast<std::size_t>(o.min_points)) continue;
    const double extent = (hi[c] - lo[c]).norm();
    if (extent < o.min_extent || extent > o.max_extent) continue;
    std::sort(component.begin(), component.end());
    objects.push_back(std::move(component));
  }
  std::stable_sort(objects.begin(), objects.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return objects;
}

}  // namespace osr::cloud
