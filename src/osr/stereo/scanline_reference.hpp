#pragma once
// The first, scalar scanline DP, kept for tests: match_scanline must give the same rows.

#include <cstdint>

#include "osr/stereo/scanline_dp.hpp"

namespace osr::stereo::testing {

void reference_match_scanline(const std::uint16_t* cost, int width, int disparities,
                              int window_area, const std::uint8_t* left_row,
                              const std::uint8_t* right_row, const ScanlineOptions& options,
                              std::int16_t* disparity, std::uint8_t* matched);

}  // namespace osr::stereo::testing
