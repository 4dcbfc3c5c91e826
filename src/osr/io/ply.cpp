#include "osr/io/ply.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>

#include "osr/io/atomic_file.hpp"
#include "osr/io/config_error.hpp"

namespace osr::io {

std::string format_ply(const PointGrid& grid, const std::vector<std::uint32_t>& labels) {
  if (!grid.consistent() || (!labels.empty() && labels.size() != grid.size())) {
    throw InputError("<point grid>", "", "labels and points disagree in size");
  }
  const std::size_t n = grid.count_valid();
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment osr scan, coloured by label\n"
      "element vertex " +
      std::to_string(n) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  out.reserve(out.size() + n * 15);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!grid.points[k].allFinite()) continue;
    char rec[15];
    std::memcpy(rec, grid.points[k].data(), 12);
    const auto c = label_rgb(labels.empty() ? 0 : labels[k]);
    std::memcpy(rec + 12, c.data(), 3);
    out.append(rec, sizeof rec);
  }
  return out;
}

void write_ply(const std::string& path, const PointGrid& grid,
               const std::vector<std::uint32_t>& labels) {
  const std::string bytes = format_ply(grid, labels);
  write_file_atomically(path, bytes);
}

}  // namespace osr::io
