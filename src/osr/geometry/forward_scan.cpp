#include "osr/geometry/forward_scan.hpp"

namespace osr::geometry {

GeometryDemoResult map_forward_scan(const HeadGeometry& head, const UrgParameters& urg,
                                    const GeometryDemoOptions& options) {
  GeometryDemoResult out;
  const int half = urg.forward_half_width(options.field_deg);
  for (int step = urg.front_step - half; step <= urg.front_step + half; ++step) {
    DemoBeam beam;
    beam.step = step;
    beam.bearing = urg.step_angle(step);
    beam.point = locate_lrf_point(head, options.angles, urg.point(step, options.range_m));
    out.left_hits += beam.point.left.ok();
    out.right_hits += beam.point.right.ok();
    out.both_hits += beam.point.left.ok() && beam.point.right.ok();
    out.beams.push_back(beam);
  }
  return out;
}

}  // namespace osr::geometry
