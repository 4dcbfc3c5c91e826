// osr demo: what the project can show today on the default (simulated) head.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "head_options.hpp"
#include "osr/draw/geometry_demo_view.hpp"
#include "osr/geometry/forward_scan.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/output_path.hpp"

namespace osr::tools {
namespace {

struct DemoOptions {
  HeadOptions head;
  double range_m = 1.0;
  std::string out_dir = "out/demo";
  bool force = false;
};

constexpr double kRadToDeg = 180.0 / M_PI;

void print_camera_summary(const char* name, const geometry::GeometryDemoResult& r, bool left) {
  double bmin = 1e9, bmax = -1e9, umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  int hits = 0;
  for (const auto& beam : r.beams) {
    const auto& p = left ? beam.point.left : beam.point.right;
    if (!p.ok()) continue;
    ++hits;
    bmin = std::min(bmin, beam.bearing), bmax = std::max(bmax, beam.bearing);
    umin = std::min(umin, p.pixel.x()), umax = std::max(umax, p.pixel.x());
    vmin = std::min(vmin, p.pixel.y()), vmax = std::max(vmax, p.pixel.y());
  }
  if (hits == 0) {
    std::printf("  %-6s camera: no beam lands in the image\n", name);
    return;
  }
  std::printf(
      "  %-6s camera: %3d beams, bearings %+6.1f°..%+6.1f°, u %6.1f..%6.1f, v %6.1f..%6.1f\n", name,
      hits, bmin * kRadToDeg, bmax * kRadToDeg, umin, umax, vmin, vmax);
}

std::string pixel_text(const geometry::Projection& p) {
  if (!p.ok()) return geometry::to_string(p.status);
  char text[32];
  std::snprintf(text, sizeof text, "(%6.1f, %6.1f)", p.pixel.x(), p.pixel.y());
  return text;
}

void run(const DemoOptions& o) {
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  const std::string png = (std::filesystem::path(o.out_dir) / "geometry.png").string();
  io::check_output_file(png, o.force, "--out");
  const geometry::HeadGeometry head = o.head.load_head();
  geometry::GeometryDemoOptions options;
  options.range_m = o.range_m;
  options.angles = o.head.angles(head);
  const UrgParameters urg;
  const geometry::GeometryDemoResult r = geometry::map_forward_scan(head, urg, options);

  std::printf("osr demo: geometry of the sensor head (%s)\n", o.head.config_name().c_str());
  std::printf("URG-04LX forward %.0f° scan, every beam at %.2f m: %zu beams, steps %d..%d\n",
              options.field_deg, o.range_m, r.beams.size(), r.beams.front().step,
              r.beams.back().step);
  print_camera_summary("left", r, true);
  print_camera_summary("right", r, false);
  std::printf("  seen by both cameras: %d beams (stereo baseline %.3f m)\n", r.both_hits,
              head.stereo_rig().baseline());
  std::printf("\n  bearing  step  robot Σr [x, y, z] m          left (u, v)        right (u, v)\n");
  for (const auto& beam : r.beams) {
    const double deg = beam.bearing * kRadToDeg;
    if (std::abs(std::remainder(deg, 10.0)) > 0.176 && beam.step != r.beams.front().step &&
        beam.step != r.beams.back().step)
      continue;  // one row per 10° of bearing
    const auto& p = beam.point.robot;
    std::printf("  %+6.1f°  %4d  [%6.3f, %6.3f, %6.3f]   %-17s  %-17s\n", deg, beam.step, p.x(),
                p.y(), p.z(), pixel_text(beam.point.left).c_str(),
                pixel_text(beam.point.right).c_str());
  }
  io::write_image(draw::render_geometry_demo(head, r, options), png);
  std::printf("\nwrote %s (left | right | top view)\n", png.c_str());
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand("demo", "Run the demo on the default (simulated) head");
  o->head.add_to(*cmd);
  cmd->add_option("--range", o->range_m, "range of every beam, metres")
      ->check(CLI::Range(0.02, 5.6))
      ->capture_default_str();
  cmd->add_option("--out", o->out_dir, "folder for the pictures")->capture_default_str();
  cmd->add_flag("--force", o->force, "replace the pictures when they exist");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
