#pragma once
// URG-04LX sensor parameters, as its SCIP 2.0 `PP` command reports them, and the geometry of
// its beams (ALGORITHMS.md §5.3). The driver fills this from PP; these defaults are the
// values a real URG-04LX reports.

#include <Eigen/Core>
#include <string>

namespace osr {

struct UrgParameters {
  std::string model = "URG-04LX";  // MODL
  int min_range_mm = 20;           // DMIN: smaller values are error codes, not ranges
  int max_range_mm = 5600;         // DMAX
  int angular_resolution = 1024;   // ARES: steps per full turn
  int first_step = 44;             // AMIN: first measurable step
  int last_step = 725;             // AMAX: last measurable step
  int front_step = 384;            // AFRT: the step along Σl's x axis
  int scan_rpm = 600;              // SCAN: motor speed, so 60/600 s = 100 ms per scan

  // Angle of a step in Σl, rad, counter-clockwise seen from above: (s − AFRT)·2π/ARES. Steps
  // may be fractional (a beam between two steps).
  double step_angle(double step) const;
  // Seconds per scan (60 / SCAN).
  double scan_period_s() const;
  // Steps of the forward field the chapter uses: AFRT ± half of `field_deg` (170° → ±242).
  int forward_half_width(double field_deg = 170.0) const;
  // The point of range r (metres) on step s, in Σl (scan plane z = 0).
  Eigen::Vector3d point(int step, double range_m) const;
  std::string validate() const;
};

}  // namespace osr
