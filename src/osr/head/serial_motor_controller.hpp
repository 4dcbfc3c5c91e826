#pragma once
// MotorController over a serial line speaking the stepper line protocol (motor_protocol.hpp,
// docs/hardware.md). A lost or garbled reply is sent again (moves are absolute, so a repeat
// cannot move twice); a board that stays silent for `retries` tries is a HardwareFault.

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "osr/head/motor_controller.hpp"
#include "osr/head/motor_protocol.hpp"
#include "osr/lrf/serial_port.hpp"

namespace osr::head {

struct SerialMotorOptions {
  std::string device = "/dev/ttyUSB0";  // the board's serial port
  int baud = 115200;
  double reply_timeout_s = 0.2;  // s, longest wait for one reply line
  int tries = 3;                 // sends of one command before the board counts as gone
  std::string validate() const;
};

class SerialMotorController final : public MotorController {
 public:
  using Opener = std::function<std::unique_ptr<lrf::SerialTransport>(std::string* error)>;
  // Opens options.device; throws HardwareFault when it is not there, InvalidOptions for bad
  // options. The second form takes the transport from `opener` (tests, a pty).
  explicit SerialMotorController(const SerialMotorOptions& options);
  SerialMotorController(const SerialMotorOptions& options, const Opener& opener);

  void move_to(const geometry::MotorPulses& target) override;
  MotorState state() override;
  void home() override;
  void stop() noexcept override;
  // VERSION's text.
  std::string version();

  // One command and its reply; HardwareFault after `tries` silent or garbled answers, or for
  // an ERR reply.
  motor::Reply transact(const motor::Command& command);

 private:
  // One reply line within the timeout; empty optional on a timeout or a closed port.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout);

  SerialMotorOptions options_;
  std::unique_ptr<lrf::SerialTransport> port_;
  std::string input_;
};

}  // namespace osr::head
