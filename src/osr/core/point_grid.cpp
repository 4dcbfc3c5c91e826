#include "osr/core/point_grid.hpp"

#include <algorithm>

namespace osr {

PointGrid::PointGrid(int width_, int height_)
    : width(width_),
      height(height_),
      points(static_cast<std::size_t>(std::max(0, width_)) * std::max(0, height_), hole()) {}

std::size_t PointGrid::count_valid() const {
  return static_cast<std::size_t>(std::count_if(
      points.begin(), points.end(), [](const Eigen::Vector3f& p) { return p.allFinite(); }));
}

bool PointGrid::consistent() const {
  return width >= 0 && height >= 0 &&
         points.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) &&
         (labels.empty() || labels.size() == points.size());
}

}  // namespace osr
