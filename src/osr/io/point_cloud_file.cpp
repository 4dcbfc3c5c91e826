#include "osr/io/point_cloud_file.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "osr/io/config_error.hpp"
#include "osr/io/pcd.hpp"
#include "osr/io/ply.hpp"

namespace osr::io {

namespace detail {
std::optional<Eigen::Vector3d> parse_vector3(const std::vector<std::string>& words,
                                             std::size_t first) {
  if (words.size() != first + 3) return std::nullopt;
  Eigen::Vector3d v;
  for (int d = 0; d < 3; ++d) {
    const std::string& w = words[first + d];
    char* end = nullptr;
    v[d] = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0' || !std::isfinite(v[d])) return std::nullopt;
  }
  return v;
}
}  // namespace detail

CloudFile read_cloud_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".pcd") return read_pcd_cloud(path);
  if (ext == ".ply") return read_ply(path);
  throw InputError(path, "", "expected a .pcd or .ply point cloud");
}

}  // namespace osr::io
