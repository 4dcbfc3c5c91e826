#pragma once
// A picture of a measured scan for people: top view (x right, y up) | side view (x right,
// z up), points coloured by label as in the PLY, objects' fitted axes drawn in white.

#include <opencv2/core.hpp>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/core/point_grid.hpp"

namespace osr::draw {

// 1200×600 BGR; the views share one scale, fitted to the grid's valid points.
cv::Mat draw_scan_views(const PointGrid& grid, const cloud::ScanMeasurement& m);

}  // namespace osr::draw
