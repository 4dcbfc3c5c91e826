#pragma once
// The geometry part of `osr demo`: the LRF's forward scan at a fixed range mapped into both
// camera images (Eq. 4, 8–10); draw/geometry_demo_view.hpp makes its picture.

#include <vector>

#include "osr/core/urg_parameters.hpp"
#include "osr/geometry/head_geometry.hpp"

namespace osr::geometry {

struct GeometryDemoOptions {
  double range_m = 1.0;      // every beam returns at this range, metres
  double field_deg = 170.0;  // the chapter's forward field of the URG-04LX
  MotorAngles angles;        // head angles, rad
};

struct DemoBeam {
  int step = 0;          // URG step index
  double bearing = 0.0;  // rad in Σl, counter-clockwise from forward
  HeadPoint point;
};

struct GeometryDemoResult {
  std::vector<DemoBeam> beams;  // in step order
  int left_hits = 0;            // beams with a pixel in the left image
  int right_hits = 0;
  int both_hits = 0;
};

GeometryDemoResult map_forward_scan(const HeadGeometry& head, const UrgParameters& urg,
                                    const GeometryDemoOptions& options);

}  // namespace osr::geometry
