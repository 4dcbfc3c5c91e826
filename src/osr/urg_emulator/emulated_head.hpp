#pragma once
// Every device of the sensor head as an emulator, for `osr run --head emulated` and the end-to-
// end tests: the URG-04LX on a pty (PtyEmulator over a simulator scene), the stepper board on
// a pty (MotorEmulator), and two cameras as image folders rendered by the simulator. The
// HardwareHead built on them runs the very code a real head runs.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "osr/geometry/head_geometry.hpp"
#include "osr/head/hardware_head.hpp"
#include "osr/head/serial_motor_controller.hpp"
#include "osr/urg_emulator/motor_emulator.hpp"
#include "osr/urg_emulator/pty_emulator.hpp"

namespace osr::urg_emulator {

struct EmulatedHeadOptions {
  std::string scene = "street";  // a simulator scene (sim::scene_names())
  std::uint64_t seed = 1;
  int frames = 30;                    // stereo frames rendered for the two cameras
  int image_width = 320;              // px of the rendered frames (the intrinsics are scaled)
  double urg_period_s = 0.1;          // s per LRF scan (the device's 100 ms)
  double motor_pulses_per_s = 40000;  // the board's pulse rate
  MotorFaults motor_faults;
  int camera_freeze_at = 0;  // 0 = never; else the right camera repeats frame N from frame N on
  head::SerialMotorOptions motor;  // device is set to the emulator's pty
  lrf::UrgDriverOptions urg;       // device is set to the emulator's pty
  head::StereoCameraOptions cameras;
  head::HardwareHeadOptions head;
  std::string validate() const;
};

class EmulatedHardware {
 public:
  // Renders the frames into a temporary folder, opens both ptys and starts serving them.
  // Throws InvalidOptions for bad options, osr::Error when a pty cannot be had.
  EmulatedHardware(const geometry::HeadGeometry& geometry, const EmulatedHeadOptions& options);
  ~EmulatedHardware();  // stops the emulators, removes the frames
  EmulatedHardware(const EmulatedHardware&) = delete;
  EmulatedHardware& operator=(const EmulatedHardware&) = delete;

  // A HardwareHead on the emulated devices (the geometry's intrinsics match the frames).
  std::unique_ptr<head::HardwareHead> make_head() const;
  const geometry::HeadGeometry& geometry() const { return geometry_; }
  const std::string& left_folder() const { return left_; }
  const std::string& right_folder() const { return right_; }
  std::size_t urg_frames_sent() const;
  std::size_t motor_commands() const { return motors_->commands(); }

 private:
  EmulatedHeadOptions options_;
  geometry::HeadGeometry geometry_;
  std::string folder_, left_, right_;
  std::unique_ptr<RangeSource> ranges_;
  std::unique_ptr<PtyEmulator> urg_;
  std::unique_ptr<MotorEmulator> motors_;
  std::string urg_path_, motor_path_;
  std::atomic<bool> stop_{false};
  std::thread urg_thread_, motor_thread_;
};

}  // namespace osr::urg_emulator
