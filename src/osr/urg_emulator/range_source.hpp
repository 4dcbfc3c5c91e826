#pragma once
// Where the URG emulator takes its ranges from: a seam so that the simulator's LRF model can
// replace the synthetic room.

#include <cstdint>
#include <vector>

#include "osr/core/urg_parameters.hpp"

namespace osr::urg_emulator {

// The URG-04LX's last step (D in the spec's table): steps 0..768 exist, AMIN..AMAX are
// measurable.
inline constexpr int kLastStep = 768;

class RangeSource {
 public:
  virtual ~RangeSource() = default;
  // The raw values (mm; < DMIN = URG error code) of scan number `scan_index` taken at
  // `time_s` seconds after power-up, one per step 0..kLastStep (out.size() = kLastStep + 1).
  // Must be deterministic in (scan_index, time_s).
  virtual void measure(const UrgParameters& urg, std::uint64_t scan_index, double time_s,
                       std::vector<std::uint16_t>& out) = 0;
};

}  // namespace osr::urg_emulator
