#pragma once
// The head's three stepping motors behind one interface: start a move to absolute pulse
// counts, read the counts back, home. Implementations: SerialMotorController (a board on a
// serial line, docs/hardware.md) and, in tests, anything that counts pulses.

#include <functional>
#include <string>

#include "osr/geometry/head_kinematics.hpp"
#include "osr/head/hardware_fault.hpp"

namespace osr::head {

struct MotorState {
  geometry::MotorPulses pulses;  // as counted by the board (there are no encoders)
  bool moving = false;           // any axis still moving
};

class MotorController {
 public:
  virtual ~MotorController() = default;
  // Starts all three axes towards `target` and returns at once. Throws HardwareFault when the
  // board refuses (a limit) or does not answer.
  virtual void move_to(const geometry::MotorPulses& target) = 0;
  // The counts and whether the motors still move. Throws HardwareFault when the board does not
  // answer.
  virtual MotorState state() = 0;
  // Runs every axis to its home switch, where the count is 0.
  virtual void home() = 0;
  // Stops every axis; never throws (called on the way out of a fault).
  virtual void stop() noexcept = 0;
  // Faults ridden out (a garbage reply, a lost reply answered on retry) go here.
  void set_fault_handler(std::function<void(const FaultReport&)> handler) {
    on_fault_ = std::move(handler);
  }

 protected:
  void report(const std::string& detail) const {
    if (on_fault_) on_fault_({FaultSource::kMotor, detail, true});
  }

 private:
  std::function<void(const FaultReport&)> on_fault_;
};

}  // namespace osr::head
