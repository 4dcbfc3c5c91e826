#pragma once
// The `hardware:` section of a head configuration (config/sensor_head.yaml, docs/hardware.md):
// which device each part of the real head is on. The geometry and calibration of the same
// file are head_config.hpp's.

#include <string>

namespace osr::io {

struct HardwareConfig {
  std::string left_camera;  // /dev/videoN, a video file or an image folder
  std::string right_camera;
  std::string urg = "/dev/ttyACM0";     // the URG-04LX's port
  std::string motors = "/dev/ttyUSB0";  // the stepper board's port
  int motor_baud = 115200;
};

// Throws InputError naming the file and key when the section or a key is missing or wrong.
// Relative camera paths that are files or folders are taken relative to the config file.
HardwareConfig load_hardware_config(const std::string& path);
HardwareConfig parse_hardware_config(const std::string& yaml_text, const std::string& file);

}  // namespace osr::io
