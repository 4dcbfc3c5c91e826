#pragma once
// A tilt scan as the head records it, before assembly: for every LRF scan the motor angles and
// the raw URG ranges. This is what `scan_raw.txt` holds (io/scan_raw.hpp), so the tilt
// assembly can be tested from raw data.

#include <cstdint>
#include <vector>

namespace osr::lrf {

struct RawScanLine {
  double time_s = 0.0;      // time of the scan's first step, seconds (simulated or host clock)
  double pan = 0.0;         // α, rad, during the scan
  double tilt_start = 0.0;  // β at the scan's first step, rad
  double tilt_end = 0.0;    // β at its last step, rad (= tilt_start when the head stood still)
  double roll = 0.0;        // γ, rad
  std::vector<std::uint16_t>
      ranges_mm;  // one per step first_step..last_step; < 20 = URG error code
};

struct RawTiltScan {
  int first_step = 44;             // URG step of ranges_mm[0]
  int last_step = 725;             // URG step of ranges_mm.back()
  std::vector<RawScanLine> lines;  // in time order: the rows J of the point grid

  int steps() const { return last_step - first_step + 1; }
  // β of step s on line j, interpolated linearly between tilt_start and tilt_end: each step is
  // measured at its own time within the scan.
  double tilt_at(const RawScanLine& line, int step) const {
    if (last_step == first_step) return line.tilt_start;
    const double t = static_cast<double>(step - first_step) / (last_step - first_step);
    return line.tilt_start + t * (line.tilt_end - line.tilt_start);
  }
};

}  // namespace osr::lrf
