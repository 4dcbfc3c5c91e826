#include "osr/cloud/segmentation.hpp"

#include <algorithm>

namespace osr::cloud {

std::string SegmentOptions::validate() const {
  if (window < 1) return "window must be >= 1";
  if (!(max_gap > 0) || !(gap_per_metre >= 0)) return "need max_gap > 0, gap_per_metre >= 0";
  if (min_points < 1) return "min_points must be >= 1";
  if (!(min_extent >= 0 && max_extent > min_extent)) return "need 0 <= min_extent < max_extent";
  return {};
}

std::vector<std::vector<std::size_t>> segment_objects(const PointGrid& grid,
                                                      const std::vector<char>& use,
                                                      const Eigen::Vector3d& viewpoint,
                                                      const SegmentOptions& o) {
  std::vector<std::vector<std::size_t>> objects;
  if (use.size() != grid.size()) return objects;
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
    if (component.size() < static_cast<std::size_t>(o.min_points)) continue;
    Eigen::Vector3f lo = grid.points[component[0]], hi = lo;
    for (std::size_t k : component) {
      lo = lo.cwiseMin(grid.points[k]);
      hi = hi.cwiseMax(grid.points[k]);
    }
    const double extent = (hi - lo).norm();
    if (extent < o.min_extent || extent > o.max_extent) continue;
    std::sort(component.begin(), component.end());
    objects.push_back(std::move(component));
  }
  std::stable_sort(objects.begin(), objects.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return objects;
}

}  // namespace osr::cloud
