#include "osr/io/hardware_config.hpp"

#include <gtest/gtest.h>

#include "osr/io/config_error.hpp"

namespace osr::io {
namespace {

TEST(HardwareConfig, ReadsTheDevicesAndResolvesRelativeFolders) {
  const HardwareConfig c = parse_hardware_config(
      "hardware:\n  left_camera: /dev/video0\n  right_camera: frames/right\n"
      "  urg: /dev/ttyACM0\n  motors: /dev/ttyUSB1\n  motor_baud: 57600\n",
      "/etc/osr/head.yaml");
  EXPECT_EQ(c.left_camera, "/dev/video0");
  EXPECT_EQ(c.right_camera, "/etc/osr/frames/right");
  EXPECT_EQ(c.motors, "/dev/ttyUSB1");
  EXPECT_EQ(c.motor_baud, 57600);
}

TEST(HardwareConfig, NamesTheFileAndKeyOfWhatIsMissingOrWrong) {
  try {
    parse_hardware_config("head: {}\n", "h.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("h.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("hardware"), std::string::npos);
  }
  try {
    parse_hardware_config(
        "hardware:\n  left_camera: a\n  right_camera: b\n  urg: u\n  motors: m\n"
        "  motor_baud: 12\n",
        "h.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("motor_baud"), std::string::npos);
  }
}

}  // namespace
}  // namespace osr::io
