#pragma once
// The picture of `osr demo`'s forward scan (eval/forward_scan.hpp) for a person to check at a
// glance.

#include <opencv2/core.hpp>

#include "osr/geometry/forward_scan.hpp"
#include "osr/geometry/head_geometry.hpp"

namespace osr::draw {

// left image | right image | top view of Σr; beams coloured by bearing, the same colour in
// every panel, beams no camera sees drawn grey in the top view.
cv::Mat render_geometry_demo(const geometry::HeadGeometry& head,
                             const geometry::GeometryDemoResult& result,
                             const geometry::GeometryDemoOptions& options);

}  // namespace osr::draw
