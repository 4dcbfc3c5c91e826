#include "osr/io/fuzz/fuzz_targets.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

#include "osr/io/config_error.hpp"
#include "osr/io/eigen_model_file.hpp"
#include "osr/io/head_config.hpp"
#include "osr/io/pcd.hpp"
#include "osr/io/ply.hpp"
#include "osr/io/robot_config.hpp"
#include "osr/io/scan_raw.hpp"
#include "osr/io/template_folder.hpp"
#include "osr/io/voc_annotation.hpp"

namespace osr::io::fuzz {

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `read`; an InputError is the expected answer to a bad file, and its message is one line.
template <typename F>
int refuse_or_check(F&& read) {
  try {
    read();
  } catch (const InputError& e) {
    const std::string what = e.what();
    check(!what.empty() && what.find('\n') == std::string::npos);
  }
  return 0;
}

}  // namespace

int pcd(const std::uint8_t* data, std::size_t size) {
  return refuse_or_check([&] {
    const CloudFile c = parse_pcd_cloud(text_of(data, size), "fuzz.pcd");
    const PointGrid& g = c.grid;
    check(g.consistent());
    check(g.size() == static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height));
    for (const auto& p : g.points) check(!p.allFinite() || p.cwiseAbs().maxCoeff() <= 1e6f);
    check(c.normals.empty() || c.normals.size() == g.size());
    check(!c.viewpoint || c.viewpoint->allFinite());
    check(!c.floor_normal || (c.floor_normal->allFinite() && c.floor_normal->norm() > 0));
  });
}

int ply(const std::uint8_t* data, std::size_t size) {
  return refuse_or_check([&] {
    const CloudFile c = parse_ply(text_of(data, size), "fuzz.ply");
    const PointGrid& g = c.grid;
    check(g.consistent() && (g.size() == 0 || g.height == 1));
    for (const auto& p : g.points) check(!p.allFinite() || p.cwiseAbs().maxCoeff() <= 1e6f);
    check(c.normals.empty() || c.normals.size() == g.size());
    check(!c.viewpoint || c.viewpoint->allFinite());
    check(!c.floor_normal || (c.floor_normal->allFinite() && c.floor_normal->norm() > 0));
  });
}

int scan_raw(const std::uint8_t* data, std::size_t size) {
  return refuse_or_check([&] {
    const lrf::RawTiltScan s = parse_scan_raw(text_of(data, size), "fuzz_scan_raw.txt");
    check(!s.lines.empty() && s.first_step >= 0 && s.last_step >= s.first_step);
    for (const auto& line : s.lines) {
      check(static_cast<int>(line.ranges_mm.size()) == s.steps());
      for (double a : {line.pan, line.tilt_start, line.tilt_end, line.roll})
        check(std::abs(a) <= 7);
    }
  });
}

int head_config(const std::uint8_t* data, std::size_t size) {
  return refuse_or_check([&] {
    const geometry::HeadGeometry h = parse_head_config(text_of(data, size), "fuzz_head.yaml");
    check(h.validate().empty());
    for (const auto* in : {&h.left_intrinsics, &h.right_intrinsics})
      check(in->width >= 1 && in->width <= 100000 && in->height >= 1 && in->height <= 100000);
  });
}

int robot_config(const std::uint8_t* data, std::size_t size) {
  return refuse_or_check([&] {
    const robot::RobotConfig c = parse_robot_config(text_of(data, size), "fuzz_osr02.yaml");
    check(c.validate().empty());
  });
}

int eigen_model(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string bytes = text_of(data + 1, size - 1);
  if ((data[0] & 1) && bytes.size() >= 8) {
    // The FNV-1a 64 of the body, so that the values behind the checksum are reached.
    std::uint64_t h = 14695981039346656037ull;
    for (std::size_t i = 0; i < bytes.size() - 8; ++i) {
      h ^= static_cast<unsigned char>(bytes[i]);
      h *= 1099511628211ull;
    }
    for (int k = 0; k < 8; ++k) bytes[bytes.size() - 8 + k] = static_cast<char>(h >> (8 * k));
  }
  return refuse_or_check([&] {
    const vision::EigenModel m = decode_eigen_model(bytes, "fuzz.osr");
    check(m.validate().empty());
    for (float v : m.template_coefficients) check(std::isfinite(v));
  });
}

int voc_annotation(const std::uint8_t* data, std::size_t size) {
  return refuse_or_check([&] {
    const VocAnnotation a = parse_voc_annotation(text_of(data, size), "fuzz/a.xml");
    check(a.width >= 1 && a.height >= 1 && a.width <= 100000 && a.height <= 100000);
    for (const auto& o : a.objects)
      check(o.box.x >= 0 && o.box.y >= 0 && o.box.width >= 1 && o.box.height >= 1 &&
            o.box.x + o.box.width <= a.width + 1 && o.box.y + o.box.height <= a.height + 1);
  });
}

int templates_json(const std::uint8_t* data, std::size_t size) {
  return refuse_or_check([&] {
    for (const auto& [file, b] : parse_templates_index(text_of(data, size), "templates.json"))
      check(b.box.width > 0 && b.box.height > 0 && std::isfinite(b.box.x) &&
            std::isfinite(b.box.y) && !b.key.empty());
  });
}

}  // namespace osr::io::fuzz
