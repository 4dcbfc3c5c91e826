#pragma once
// PLY point clouds (binary little-endian, x y z float + red green blue uchar) coloured by
// label, for MeshLab and CloudCompare. Holes are left out.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "osr/core/label_colour.hpp"
#include "osr/core/point_grid.hpp"

namespace osr::io {

// The bytes of the PLY file of the valid points, each coloured by labels[k] (labels must be
// empty — all grey — or one per point).
std::string format_ply(const PointGrid& grid, const std::vector<std::uint32_t>& labels);

// Writes format_ply to `path` via a temporary file. Throws InputError if it cannot.
void write_ply(const std::string& path, const PointGrid& grid,
               const std::vector<std::uint32_t>& labels);

}  // namespace osr::io
