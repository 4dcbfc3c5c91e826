#pragma once
// The stepper board on a pseudo-terminal: a pty whose slave a client (SerialMotorController,
// or a terminal) opens like /dev/ttyUSB0, answered line by line by StepperBoard in real time.

#include <atomic>
#include <mutex>
#include <string>

#include "osr/urg_emulator/pty.hpp"
#include "osr/urg_emulator/stepper_board.hpp"

namespace osr::urg_emulator {

class MotorEmulator {
 public:
  explicit MotorEmulator(const StepperBoardOptions& options = {});
  ~MotorEmulator();
  MotorEmulator(const MotorEmulator&) = delete;
  MotorEmulator& operator=(const MotorEmulator&) = delete;

  // Creates the pty; returns the slave path. Throws osr::Error when no pty can be had.
  std::string open();
  // Serves until `stop` is true (checked every 5 ms). Call after open().
  void run(const std::atomic<bool>& stop);
  std::size_t commands() const;

 private:
  StepperBoard board_;
  RawPty pty_;
  std::string input_;
  mutable std::mutex mutex_;
};

}  // namespace osr::urg_emulator
