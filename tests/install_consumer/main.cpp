// Projects an LRF point with the installed library and prints the left pixel.
#include <cstdio>

#include "osr/geometry/head_geometry.hpp"
#include "osr/io/head_config.hpp"

int main() {
  const auto head = osr::io::default_head_geometry();
  const auto p = osr::geometry::locate_lrf_point(head, {}, {1.0, 0.0, 0.0});
  if (!p.left.ok()) return 1;
  std::printf("%.1f %.1f\n", p.left.pixel.x(), p.left.pixel.y());
  return 0;
}
