#include "osr/stereo/depth.hpp"

#include "osr/core/error.hpp"

namespace osr::stereo {

PointGrid disparity_to_points(const cv::Mat& disparity, const RectifiedGeometry& geometry) {
  OSR_CHECK(disparity.type() == CV_32FC1 && disparity.cols == geometry.width &&
                disparity.rows == geometry.height,
            "disparity_to_points: a CV_32FC1 map of the rectified size");
  PointGrid grid(disparity.cols, disparity.rows);
  for (int v = 0; v < disparity.rows; ++v)
    for (int u = 0; u < disparity.cols; ++u) {
      const float d = disparity.at<float>(v, u);
      if (d > 0) grid.at(u, v) = geometry.left_camera_point(u, v, d).cast<float>();
    }
  return grid;
}

PointGrid transform_points(const PointGrid& grid, const geometry::Transform& to_from_grid) {
  PointGrid out = grid;
  const Eigen::Isometry3f t = to_from_grid.cast<float>();
  for (auto& p : out.points)
    if (p.allFinite()) p = t * p;
  return out;
}

}  // namespace osr::stereo
