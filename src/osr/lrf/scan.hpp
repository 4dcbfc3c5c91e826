#pragma once
// One decoded URG scan (SCIP 2.0 GD/GS/MD/MS reply), ALGORITHMS.md §5.

#include <chrono>
#include <cstdint>
#include <limits>
#include <vector>

namespace osr::lrf {

struct Scan {
  int first_step = 44;  // URG step of value 0 (the start step of the request)
  int last_step = 725;  // end step of the request
  int cluster = 1;      // steps grouped into one value (the cluster count; 0 is sent as 1)
  // The device's 24-bit millisecond counter at the scan's step 0 (wraps every 2^24 ms).
  std::uint32_t device_time_ms = 0;
  // Host clock when the whole reply had arrived.
  std::chrono::system_clock::time_point host_time{};
  // The values as the device sent them, in mm, one per cluster: ranges_mm[k] covers steps
  // first_step + k·cluster … first_step + (k+1)·cluster − 1. Values < min_range_mm are codes.
  std::vector<std::uint16_t> ranges_mm;
  int min_range_mm = 20;    // DMIN of the device: smaller values are error codes (§5.2)
  int max_range_mm = 5600;  // DMAX of the device

  std::size_t size() const { return ranges_mm.size(); }
  // The step of value k (the first step of its cluster).
  int step(std::size_t k) const { return first_step + static_cast<int>(k) * cluster; }
  // True when value k is an error code (< DMIN): no return, never a point.
  bool is_error(std::size_t k) const { return ranges_mm[k] < min_range_mm; }
  // Range of value k in metres; NaN for an error code or a value above DMAX.
  double range_m(std::size_t k) const {
    const int r = ranges_mm[k];
    if (r < min_range_mm || r > max_range_mm) return std::numeric_limits<double>::quiet_NaN();
    return r * 1e-3;
  }
  // Every range in metres (NaN where there is none), one per value.
  std::vector<double> ranges_m() const {
    std::vector<double> out(size());
    for (std::size_t k = 0; k < size(); ++k) out[k] = range_m(k);
    return out;
  }
  // Number of error codes.
  std::size_t error_count() const {
    std::size_t n = 0;
    for (std::size_t k = 0; k < size(); ++k) n += is_error(k);
    return n;
  }
};

}  // namespace osr::lrf
