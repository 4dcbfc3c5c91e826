#pragma once
// Segmentation of the points left after plane removal into objects (ALGORITHMS.md §7.6.2):
// grid neighbours within a small index window join when their 3-D gap is below a threshold;
// nearby pieces of one object join; the connected components pass size filters.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"

namespace osr::cloud {

struct SegmentOptions {
  int window = 2;         // grid steps: neighbours up to this far in i and j are tested
  double max_gap = 0.02;  // m: 3-D gap that still joins, near the sensor (§7.6.2: 15–20 mm)
  // m per m of range from the viewpoint added to max_gap: the grid's spacing grows with range
  // (0.5° tilt steps are 17 mm apart at 2 m) and so does the URG's noise (1 %).
  double gap_per_metre = 0.012;
  // m: components this close (nearest points) join when the joined extent stays within
  // merge_max_extent: clear PET lets a band of beams through, which cuts a bottle's cap from
  // its body by 40–50 mm (the litter of a street lies farther apart than that).
  double merge_gap = 0.06;
  double merge_max_extent = 0.4;  // m: the longest bottle and some
  // m: and when the smaller one's centroid lies this close to the larger one's principal axis
  // (a cap beyond its body, not a pedestrian's foot beside a standing bottle).
  double merge_off_axis = 0.05;
  int min_points = 15;       // points an object needs
  double min_extent = 0.04;  // m: its largest extent must reach this (not a speck)
  double max_extent = 0.6;   // m: and not exceed this (not a wall remnant)
  std::string validate() const;
};

// Components of the points with use[k] != 0, each a list of grid indices, largest first. A
// cloud without a grid (height 1) joins the used points within the gap of each other instead.
// `viewpoint` (the sensor, grid frame) sets the range for gap_per_metre.
std::vector<std::vector<std::size_t>> segment_objects(const PointGrid& grid,
                                                      const std::vector<char>& use,
                                                      const Eigen::Vector3d& viewpoint,
                                                      const SegmentOptions& options);

}  // namespace osr::cloud
