#pragma once
// PLY point clouds. Written: binary little-endian, x y z float + red green blue uchar,
// coloured by label, for MeshLab and CloudCompare; holes are left out. Read: a cloud as a user
// brings it (ascii or binary little-endian; vertex properties x y z, optional nx ny nz and
// label, others skipped).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "osr/core/label_colour.hpp"
#include "osr/core/point_grid.hpp"
#include "osr/io/point_cloud_file.hpp"

namespace osr::io {

// The bytes of the PLY file of the valid points, each coloured by labels[k] (labels must be
// empty — all grey — or one per point).
std::string format_ply(const PointGrid& grid, const std::vector<std::uint32_t>& labels);

// Writes format_ply to `path` via a temporary file. Throws InputError if it cannot.
void write_ply(const std::string& path, const PointGrid& grid,
               const std::vector<std::uint32_t>& labels);

// The vertices of a PLY file as one row (N×1, a cloud without a grid): x y z (any numeric
// type), nx ny nz (or normal_x …) as the file's normals, `label` as point labels, and the
// comments "viewpoint X Y Z" and "floor_normal X Y Z". Elements after the vertices (faces)
// are ignored. Throws InputError naming the file and what is wrong: not PLY, big-endian,
// no vertex element, no x y z, an unknown type, truncated or unreadable data.
CloudFile read_ply(const std::string& path);
CloudFile parse_ply(const std::string& bytes, const std::string& file);

}  // namespace osr::io
