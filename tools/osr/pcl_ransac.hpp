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

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace osr::tools
