#include "osr/cloud/segmentation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include "osr/cloud/point_neighbours.hpp"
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

namespace {

// Connected pieces, each with its points' bounding box.
struct Pieces {
  std::vector<std::vector<std::size_t>> points;  // grid indices of each piece
  std::vector<Eigen::Vector3f> lo, hi;           // the box's corners, per piece
  std::size_t size() const { return points.size(); }
};

// The connected pieces of the used, valid points by flood fill: `joined(k, gap, out)` lists in
// `out` the used, valid points within `gap` of point k, the gap growing with the distance from
// the viewpoint (max_gap + gap_per_metre × distance). In the order of their first point.
template <class Joined>
std::vector<std::vector<std::size_t>> flood_fill(const PointGrid& grid,
                                                 const std::vector<char>& use,
                                                 const Eigen::Vector3d& viewpoint,
                                                 const SegmentOptions& o, Joined&& joined) {
  std::vector<std::vector<std::size_t>> pieces;
  std::vector<char> seen(grid.size(), 0);
  const Eigen::Vector3f view = viewpoint.cast<float>();
  std::vector<std::size_t> stack, near;
  for (std::size_t seed = 0; seed < grid.size(); ++seed) {
    if (seen[seed] || !use[seed] || !grid.points[seed].allFinite()) continue;
    std::vector<std::size_t> component;
    stack.assign(1, seed);
    seen[seed] = 1;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      component.push_back(k);
      const float gap =
          static_cast<float>(o.max_gap + o.gap_per_metre * (grid.points[k] - view).norm());
      near.clear();
      joined(k, gap, near);
      for (std::size_t q : near) {
        if (seen[q]) continue;
        seen[q] = 1;
        stack.push_back(q);
      }
    }
    pieces.push_back(std::move(component));
  }
  return pieces;
}

// Over the grid: neighbours within `window` grid steps.
std::vector<std::vector<std::size_t>> connected_pieces(const PointGrid& grid,
                                                       const std::vector<char>& use,
                                                       const Eigen::Vector3d& viewpoint,
                                                       const SegmentOptions& o) {
  return flood_fill(grid, use, viewpoint, o,
                    [&](std::size_t k, float gap, std::vector<std::size_t>& out) {
                      const int i = static_cast<int>(k % grid.width);
                      const int j = static_cast<int>(k / grid.width);
                      for (int nj = std::max(0, j - o.window);
                           nj <= std::min(grid.height - 1, j + o.window); ++nj) {
                        for (int ni = std::max(0, i - o.window);
                             ni <= std::min(grid.width - 1, i + o.window); ++ni) {
                          const std::size_t q = grid.index(ni, nj);
                          if (!use[q] || !grid.points[q].allFinite()) continue;
                          if ((grid.points[q] - grid.points[k]).squaredNorm() > gap * gap) continue;
                          out.push_back(q);
                        }
                      }
                    });
}

// A cloud without a grid (height 1): neighbours found in a k-d tree over the used points.
std::vector<std::vector<std::size_t>> connected_pieces_unorganised(const PointGrid& grid,
                                                                   const std::vector<char>& use,
                                                                   const Eigen::Vector3d& viewpoint,
                                                                   const SegmentOptions& o) {
  const PointNeighbours neighbours(grid, &use);
  return flood_fill(grid, use, viewpoint, o,
                    [&](std::size_t k, float gap, std::vector<std::size_t>& out) {
                      neighbours.within(grid.points[k], gap, out);
                    });
}

// The pieces with their bounding boxes.
Pieces with_boxes(const PointGrid& grid, std::vector<std::vector<std::size_t>> points) {
  Pieces p;
  p.points = std::move(points);
  const std::size_t n = p.size();
  p.lo.resize(n);
  p.hi.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    p.lo[c] = p.hi[c] = grid.points[p.points[c][0]];
    for (std::size_t k : p.points[c]) {
      p.lo[c] = p.lo[c].cwiseMin(grid.points[k]);
      p.hi[c] = p.hi[c].cwiseMax(grid.points[k]);
    }
  }
  return p;
}

// m: the gap between pieces a and b — their boxes' when that exceeds merge_gap, else that of
// their nearest points.
float gap_between(const PointGrid& grid, const Pieces& p, std::size_t a, std::size_t b,
                  double merge_gap) {
  const float box = (p.lo[b] - p.hi[a]).cwiseMax(p.lo[a] - p.hi[b]).cwiseMax(0.0f).norm();
  if (box > merge_gap) return box;
  float best = std::numeric_limits<float>::max();
  for (std::size_t i : p.points[a]) {
    for (std::size_t j : p.points[b]) {
      best = std::min(best, (grid.points[i] - grid.points[j]).squaredNorm());
    }
  }
  return std::sqrt(best);
}

// Σr: the mean of a piece's points.
Eigen::Vector3d centroid(const PointGrid& grid, const std::vector<std::size_t>& piece) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (std::size_t k : piece) c += grid.points[k].cast<double>();
  return Eigen::Vector3d(c / static_cast<double>(piece.size()));
}

// Σr: a piece's centroid and principal axis (the covariance's largest eigenvector, unit).
std::pair<Eigen::Vector3d, Eigen::Vector3d> principal_axis(const PointGrid& grid,
                                                           const std::vector<std::size_t>& piece) {
  const Eigen::Vector3d c = centroid(grid, piece);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t k : piece) {
    const Eigen::Vector3d d = grid.points[k].cast<double>() - c;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return std::pair<Eigen::Vector3d, Eigen::Vector3d>(c, eig.eigenvectors().col(2));
}

// The pairs (gap, a, b), a < b, of pieces no larger than merge_max_extent whose gap is at most
// merge_gap: those that could be parts of one object. Nearest first.
std::vector<std::tuple<float, std::size_t, std::size_t>> near_pairs(const PointGrid& grid,
                                                                    const Pieces& p,
                                                                    const SegmentOptions& o) {
  std::vector<std::tuple<float, std::size_t, std::size_t>> near;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if ((p.hi[a] - p.lo[a]).norm() > o.merge_max_extent) continue;
    for (std::size_t b = a + 1; b < p.size(); ++b) {
      if ((p.hi[b] - p.lo[b]).norm() > o.merge_max_extent) continue;
      const float g = gap_between(grid, p, a, b, o.merge_gap);
      if (g <= o.merge_gap) near.emplace_back(g, a, b);
    }
  }
  std::sort(near.begin(), near.end());
  return near;
}

// The root of c's set in a union-find forest, halving the path on the way.
std::size_t find_root(std::vector<std::size_t>& root, std::size_t c) {
  while (root[c] != c) c = root[c] = root[root[c]];
  return c;
}

// Joins the near pairs, nearest first, into the larger set's root (its points and box), when
// the union stays within merge_max_extent and the smaller piece lies on the larger one's axis
// (a cap beyond its body), not beside it (a foot beside a standing bottle). Returns the
// union-find forest; the joined pieces are left empty.
std::vector<std::size_t> merge_near_pieces(
    const PointGrid& grid, Pieces& p,
    const std::vector<std::tuple<float, std::size_t, std::size_t>>& near, const SegmentOptions& o) {
  std::vector<std::size_t> root(p.size());
  std::iota(root.begin(), root.end(), std::size_t{0});
  for (const auto& [g, a0, b0] : near) {
    const std::size_t a = find_root(root, a0), b = find_root(root, b0);
    if (a == b) continue;
    const Eigen::Vector3f l = p.lo[a].cwiseMin(p.lo[b]), h = p.hi[a].cwiseMax(p.hi[b]);
    if ((h - l).norm() > o.merge_max_extent) continue;
    const bool a_larger = p.points[a].size() >= p.points[b].size();
    const Eigen::Vector3d small_centre = centroid(grid, p.points[a_larger ? b : a]);
    const auto [centre, axis] = principal_axis(grid, p.points[a_larger ? a : b]);
    const Eigen::Vector3d off = small_centre - centre;
    if ((off - axis * off.dot(axis)).norm() > o.merge_off_axis) continue;
    root[b] = a;
    p.lo[a] = l;
    p.hi[a] = h;
    p.points[a].insert(p.points[a].end(), p.points[b].begin(), p.points[b].end());
    p.points[b].clear();
  }
  return root;
}

// The merged pieces with at least min_points points and an extent in [min_extent,
// max_extent], each sorted, largest first (ties in piece order).
std::vector<std::vector<std::size_t>> objects_of(Pieces& p, std::vector<std::size_t>& root,
                                                 const SegmentOptions& o) {
  std::vector<std::vector<std::size_t>> objects;
  for (std::size_t c = 0; c < p.size(); ++c) {
    if (find_root(root, c) != c) continue;
    std::vector<std::size_t>& component = p.points[c];
    if (component.size() < static_cast<std::size_t>(o.min_points)) continue;
    const double extent = (p.hi[c] - p.lo[c]).norm();
    if (extent < o.min_extent || extent > o.max_extent) continue;
    std::sort(component.begin(), component.end());
    objects.push_back(std::move(component));
  }
  std::stable_sort(objects.begin(), objects.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return objects;
}

}  // namespace

// §7.6.2 step 2: connected pieces over the grid, then the pieces of one object (a cap beyond a
// body, split by a gap) joined, then the objects kept by size.
std::vector<std::vector<std::size_t>> segment_objects(const PointGrid& grid,
                                                      const std::vector<char>& use,
                                                      const Eigen::Vector3d& viewpoint,
                                                      const SegmentOptions& o) {
  require_valid(o, "segment_objects");
  OSR_CHECK(use.size() == grid.size(), "segment_objects: one use flag per grid point");
  Pieces pieces =
      with_boxes(grid, grid.height == 1 ? connected_pieces_unorganised(grid, use, viewpoint, o)
                                        : connected_pieces(grid, use, viewpoint, o));
  std::vector<std::size_t> root = merge_near_pieces(grid, pieces, near_pairs(grid, pieces, o), o);
  return objects_of(pieces, root, o);
}

}  // namespace osr::cloud
