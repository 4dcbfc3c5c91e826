#pragma once
// Disparity → depth → points: the organised cloud of a rectified disparity map in Σcl, and the
// same cloud carried into another frame (Σr with the head's H^r_cl, Eq. 7).

#include <opencv2/core.hpp>

#include "osr/core/point_grid.hpp"
#include "osr/geometry/transform.hpp"
#include "osr/stereo/rectification.hpp"

namespace osr::stereo {

// One point per pixel of `disparity` (CV_32FC1, px, 0 = unknown → hole), in Σcl, metres.
// Throws osr::ContractViolation when the map is not CV_32FC1 of the geometry's size.
PointGrid disparity_to_points(const cv::Mat& disparity, const RectifiedGeometry& geometry);

// Every valid point p of `grid` as to_from_grid·p (holes stay holes).
PointGrid transform_points(const PointGrid& grid, const geometry::Transform& to_from_grid);

}  // namespace osr::stereo
