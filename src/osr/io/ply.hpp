#pragma once
// PLY point clouds (binary little-endian, x y z float + red green blue uchar) coloured by
// label, for MeshLab and CloudCompare. Holes are left out.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"

namespace osr::io {

// The colour of a label: 0 grey (none), 1 blue-grey (floor), 2 green (other planes), 3–99
// yellow, ≥ 100 one of a cycle of bright colours (objects).
std::array<std::uint8_t, 3> label_colour(std::uint32_t label);

// The bytes of the PLY file of the valid points, each coloured by labels[k] (labels must be
// empty — all grey — or one per point).
std::string format_ply(const PointGrid& grid, const std::vector<std::uint32_t>& labels);

// Writes format_ply to `path` via a temporary file. Throws InputError if it cannot.
void write_ply(const std::string& path, const PointGrid& grid,
               const std::vector<std::uint32_t>& labels);

}  // namespace osr::io
