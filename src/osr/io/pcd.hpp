#pragma once
// PCD point-cloud files as the Point Cloud Library writes them (format v0.7): `DATA ascii`,
// `binary` and `binary_compressed` (LZF, field-major). Organised clouds keep WIDTH×HEIGHT
// with NaN holes; an unorganised cloud (HEIGHT 1) loads as width = N, height = 1.

#include <string>

#include "osr/core/point_grid.hpp"
#include "osr/io/point_cloud_file.hpp"

namespace osr::io {

enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };

// Reads fields x y z (required, type F size 4 or 8) and `label` (kept when present, type U
// or I); other fields (rgb, normals, padding `_`) are skipped. Throws InputError naming the
// file and what is wrong: a missing or unknown header key, an unknown field type, header
// entries that disagree (POINTS ≠ WIDTH·HEIGHT, SIZE/TYPE/COUNT lengths), truncated or
// undecodable data.
PointGrid read_pcd(const std::string& path);

// The same from the bytes of a file; `file` names it in errors.
PointGrid parse_pcd(const std::string& bytes, const std::string& file);

// The same, with the file's normals (fields normal_x, normal_y, normal_z, type F), its
// VIEWPOINT's position (when not PCL's default, identity at the origin) and a
// "# floor_normal X Y Z" comment line.
CloudFile read_pcd_cloud(const std::string& path);
CloudFile parse_pcd_cloud(const std::string& bytes, const std::string& file);

// Writes x y z (F 4) and, when the grid has labels, `label` (U 4), organised WIDTH×HEIGHT,
// readable by PCL. Writes to a temporary file beside `path` and renames it, so a failed
// write leaves any existing file untouched. Throws InputError when the grid is inconsistent
// or the file cannot be written.
void write_pcd(const std::string& path, const PointGrid& grid,
               PcdEncoding encoding = PcdEncoding::kBinaryCompressed);

// The bytes write_pcd would write.
std::string format_pcd(const PointGrid& grid, PcdEncoding encoding);

}  // namespace osr::io
