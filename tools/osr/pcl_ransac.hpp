#pragma once
// The benchmark baseline of `osr bench scan`: PCL's RANSAC plane segmentation
// (pcl::SACSegmentation, SACMODEL_PLANE, SAC_RANSAC). Built only with -DOSR_BUILD_PCL_BENCH=ON.

#include <cstddef>
#include <vector>

#include "osr/core/point_grid.hpp"

namespace osr::tools {

// A PCL cloud of the grid's valid points, kept between runs so conversion is not timed.
class PclRansacBaseline {
 public:
  explicit PclRansacBaseline(const PointGrid& grid);
  ~PclRansacBaseline();
  PclRansacBaseline(const PclRansacBaseline&) = delete;
  PclRansacBaseline& operator=(const PclRansacBaseline&) = delete;

  // Grid indices of the inliers of the plane RANSAC finds at `distance` (m), with PCL's
  // default iteration count and optimised coefficients.
  std::vector<std::size_t> segment(double distance) const;
  // PCL's pipeline for a cloud without a grid (issue 15): normals from the k nearest
  // neighbours (pcl::NormalEstimation, k-d tree, one thread), then RANSAC on points and
  // normals (SACMODEL_NORMAL_PLANE, normal distance weight 0.02: the best floor F1 of 0.02, 0.05
  // and 0.1 at k 10, 20, 50 on a simulated street scan) at `distance`.
  std::vector<std::size_t> segment_with_normals(double distance, int k) const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace osr::tools
