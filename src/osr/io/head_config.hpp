#pragma once
// The sensor-head configuration file (config/sensor_head.yaml): motors, LRF mounting and the
// two cameras, whose intrinsics use the field names of ROS camera_info YAML.

#include <string>

#include "osr/geometry/head_geometry.hpp"

namespace osr::io {

// Reads and validates a head configuration file. Throws InputError naming the file, the key
// and what was expected.
geometry::HeadGeometry load_head_config(const std::string& path);

// The same from text; `file` names it in errors and resolves relative `intrinsics_file`s.
geometry::HeadGeometry parse_head_config(const std::string& yaml_text, const std::string& file);

// The shipped default head (config/sensor_head.yaml, embedded at build time), so that the
// program runs anywhere without a config file.
const std::string& default_head_config_yaml();
geometry::HeadGeometry default_head_geometry();

// The name used for the embedded default in messages.
inline constexpr const char* kEmbeddedHeadConfigName = "<embedded config/sensor_head.yaml>";

}  // namespace osr::io
