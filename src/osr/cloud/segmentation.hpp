#pragma once
// Segmentation of the points left after plane removal into objects (ALGORITHMS.md §7.6.2):
// grid neighbours within a small index window join when their 3-D gap is below a threshold;
// the connected components pass size filters.

#include <cstddef>
#include <string>
#include <vector>

#include "osr/cloud/point_grid.hpp"

namespace osr::cloud {

struct SegmentOptions {
  int window = 2;            // grid steps: neighbours up to this far in i and j are tested
  double max_gap = 0.03;     // m: 3-D gap that still joins (≈ 2 tilt steps of 0.5° at 1.5 m)
  int min_points = 25;       // points an object needs
  double min_extent = 0.04;  // m: its largest extent must reach this (not a speck)
  double max_extent = 0.6;   // m: and not exceed this (not a wall remnant)
  std::string validate() const;
};

// Components of the points with use[k] != 0, each a list of grid indices, largest first.
std::vector<std::vector<std::size_t>> segment_objects(const PointGrid& grid,
                                                      const std::vector<char>& use,
                                                      const SegmentOptions& options);

}  // namespace osr::cloud
