#pragma once
// A point cloud as a user brings it (PCD or PLY): its points (organised or one row), the
// file's own normals when it has them, and where its sensor and floor are when it says.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"

namespace osr::io {

struct CloudFile {
  PointGrid grid;  // organised WIDTH×HEIGHT, or N×1 for a cloud without a grid
  // Empty, or one per point (NaN where the file has none): PCD normal_x/_y/_z, PLY nx/ny/nz.
  std::vector<Eigen::Vector3f> normals;
  // The sensor's position in the cloud's frame: a PCD VIEWPOINT other than PCL's default
  // "0 0 0 1 0 0 0", a PLY "comment viewpoint X Y Z".
  std::optional<Eigen::Vector3d> viewpoint;
  // The floor's normal in the cloud's frame: a PCD "# floor_normal X Y Z" comment line, a PLY
  // "comment floor_normal X Y Z".
  std::optional<Eigen::Vector3d> floor_normal;
};

// A .pcd or .ply file by its extension. Throws InputError (naming the file and what is wrong)
// on anything else, or a file its reader refuses.
CloudFile read_cloud_file(const std::string& path);

namespace detail {
// "X Y Z" words after a comment's key as a vector; nullopt unless three finite numbers.
std::optional<Eigen::Vector3d> parse_vector3(const std::vector<std::string>& words,
                                             std::size_t first);
}  // namespace detail

}  // namespace osr::io
