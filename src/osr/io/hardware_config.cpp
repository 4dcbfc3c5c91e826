#include "osr/io/hardware_config.hpp"

#include <filesystem>

#include "osr/io/detail/yaml_reader.hpp"
#include "osr/io/read_file.hpp"

namespace osr::io {
namespace {

using detail::YamlNode;

// A camera source: a device stays as written, a relative path is the config file's.
std::string camera_source(const YamlNode& node, const std::string& key, const std::string& file) {
  const std::string source = node.text(key);
  if (source.empty()) node.fail(key, "expected a device, a video file or an image folder");
  if (source.rfind("/dev/", 0) == 0 || std::filesystem::path(source).is_absolute()) return source;
  return (std::filesystem::path(file).parent_path() / source).string();
}

}  // namespace

HardwareConfig parse_hardware_config(const std::string& yaml_text, const std::string& file) {
  const YamlNode root = YamlNode::parse(yaml_text, file);
  const YamlNode hw = root.child("hardware");
  HardwareConfig c;
  c.left_camera = camera_source(hw, "left_camera", file);
  c.right_camera = camera_source(hw, "right_camera", file);
  c.urg = hw.text("urg");
  c.motors = hw.text("motors");
  if (hw.has("motor_baud")) {
    const long long baud = hw.integer("motor_baud");
    if (baud < 9600 || baud > 500000) hw.fail("motor_baud", "expected 9600 … 500000");
    c.motor_baud = static_cast<int>(baud);
  }
  return c;
}

HardwareConfig load_hardware_config(const std::string& path) {
  return parse_hardware_config(read_regular_file(path, kMaxConfigBytes, "YAML"), path);
}

}  // namespace osr::io
