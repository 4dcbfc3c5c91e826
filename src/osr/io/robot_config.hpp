#pragma once
// The robot configuration file (config/osr02.yaml): the OSR-02's body, base, arms, hand-eye
// cameras, bins and safety scanner (robot::RobotConfig).

#include <string>

#include "osr/robot/robot_config.hpp"

namespace osr::io {

// Reads and validates a robot configuration file. Throws InputError naming the file, the key
// and what was expected (a misspelt key is an error, not ignored).
robot::RobotConfig load_robot_config(const std::string& path);

// The same from text; `file` names it in errors.
robot::RobotConfig parse_robot_config(const std::string& yaml_text, const std::string& file);

// The shipped default robot (config/osr02.yaml, embedded at build time).
const std::string& default_robot_config_yaml();
robot::RobotConfig default_robot_config();

inline constexpr const char* kEmbeddedRobotConfigName = "<embedded config/osr02.yaml>";

}  // namespace osr::io
