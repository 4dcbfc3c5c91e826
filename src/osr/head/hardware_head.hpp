#pragma once
// The real sensor head: head::SensorHead over two cameras (stereo_camera.hpp), a stepper board
// (motor_controller.hpp) and a URG-04LX (lrf::UrgDriver), on the host's steady clock. Faults
// the devices ride out are kept as FaultReports; what they cannot get past is a HardwareFault.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "osr/head/motor_controller.hpp"
#include "osr/head/sensor_head.hpp"
#include "osr/head/stereo_camera.hpp"
#include "osr/lrf/urg_driver.hpp"

namespace osr::head {

struct HardwareHeadOptions {
  double move_timeout_s = 10.0;  // s, longest a move may take before the board counts as stuck
  double poll_s = 0.005;         // s, between position polls while moving
  int move_tries = 2;            // moves of one target when the counts come back wrong (lost steps)
  std::string validate() const;
};

class HardwareHead final : public SensorHead {
 public:
  // Takes the devices as built (connects the URG if it is not yet). Throws HardwareFault when
  // a device is not there, InvalidOptions for bad options.
  HardwareHead(const geometry::HeadGeometry& geometry, std::unique_ptr<StereoCamera> cameras,
               std::unique_ptr<MotorController> motors, std::unique_ptr<lrf::UrgDriver> urg,
               const HardwareHeadOptions& options = {});
  ~HardwareHead() override;

  const geometry::HeadGeometry& geometry() const override { return geometry_; }
  const UrgParameters& urg() const override { return urg_parameters_; }
  Duration now() const override;
  void wait(Duration duration) override;
  geometry::MotorAngles angles() const override;
  std::optional<Duration> move_to(const geometry::MotorAngles& target) override;
  StereoFrame grab_stereo() override;
  lrf::RawScanLine scan() override;

  // Faults ridden out since the head was opened, in order.
  const std::vector<FaultReport>& faults() const { return faults_; }
  geometry::MotorPulses pulses() const { return pulses_; }

 private:
  void record(const FaultReport& fault) { faults_.push_back(fault); }
  // The URG's timestamp of a scan's first step on the head clock (seconds): the 24-bit
  // millisecond counter unwrapped and tied to the host clock at the first scan.
  double scan_time_s(const lrf::Scan& scan);

  geometry::HeadGeometry geometry_;
  std::unique_ptr<StereoCamera> cameras_;
  std::unique_ptr<MotorController> motors_;
  std::unique_ptr<lrf::UrgDriver> urg_;
  HardwareHeadOptions options_;
  UrgParameters urg_parameters_;
  std::chrono::steady_clock::time_point opened_;
  geometry::MotorPulses pulses_;
  std::vector<FaultReport> faults_;
  // Device clock → head clock: offset (s) and the unwrapped counter's last value.
  bool have_offset_ = false;
  double device_offset_s_ = 0.0;
  std::int64_t last_device_ms_ = 0;
};

}  // namespace osr::head
