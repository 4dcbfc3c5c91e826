#pragma once
// Spatial neighbours of the points of a cloud without a grid (an unorganised cloud): a k-d tree
// (nanoflann) over the chosen points, answering k-nearest and fixed-radius queries with grid
// indices. nanoflann stays inside point_neighbours.cpp.

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "osr/core/point_grid.hpp"

namespace osr::cloud {

class PointNeighbours {
 public:
  // Indexes the finite points of `grid` (those with use[k] != 0 too, when `use` is given).
  explicit PointNeighbours(const PointGrid& grid, const std::vector<char>* use = nullptr);
  ~PointNeighbours();
  PointNeighbours(const PointNeighbours&) = delete;
  PointNeighbours& operator=(const PointNeighbours&) = delete;

  std::size_t size() const;  // points indexed
  // The (at most) k indexed points nearest to x, nearest first: grid indices into `out`.
  // Returns the squared distance of the farthest one (0 when none).
  float nearest(const Eigen::Vector3f& x, int k, std::vector<std::size_t>& out) const;
  // The indexed points within `radius` of x (any order): grid indices into `out`.
  void within(const Eigen::Vector3f& x, float radius, std::vector<std::size_t>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace osr::cloud
