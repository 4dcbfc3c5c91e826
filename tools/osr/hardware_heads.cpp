// osr run, osr ros, osr record --head hw: the devices of the config's hardware: section.

#include "hardware_heads.hpp"

#include <CLI/CLI.hpp>

#include "osr/head/serial_motor_controller.hpp"
#include "osr/head/stereo_camera.hpp"
#include "osr/io/hardware_config.hpp"
#include "osr/lrf/urg_driver.hpp"

namespace osr::tools {

std::unique_ptr<head::HardwareHead> open_hardware_head(const HeadOptions& options) {
  if (options.config.empty())
    throw CLI::ValidationError("--config",
                               "--head hw needs the head's config (its hardware: section)");
  const geometry::HeadGeometry geometry = options.load_head();
  const io::HardwareConfig hw = io::load_hardware_config(options.config);
  head::SerialMotorOptions motor;
  motor.device = hw.motors;
  motor.baud = hw.motor_baud;
  lrf::UrgDriverOptions urg;
  urg.device = hw.urg;
  auto cameras =
      std::make_unique<head::StereoCamera>(std::make_unique<head::VideoCamera>(hw.left_camera),
                                           std::make_unique<head::VideoCamera>(hw.right_camera));
  return std::make_unique<head::HardwareHead>(geometry, std::move(cameras),
                                              std::make_unique<head::SerialMotorController>(motor),
                                              std::make_unique<lrf::UrgDriver>(urg));
}

}  // namespace osr::tools
