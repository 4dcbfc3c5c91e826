#include "osr/urg_emulator/motor_emulator.hpp"

#include <poll.h>
#include <unistd.h>

#include <chrono>

namespace osr::urg_emulator {

MotorEmulator::MotorEmulator(const StepperBoardOptions& options) : board_(options) {}

MotorEmulator::~MotorEmulator() { close_raw_pty(pty_); }

std::string MotorEmulator::open() {
  pty_ = open_raw_pty();
  return pty_.slave_path;
}

std::size_t MotorEmulator::commands() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return board_.commands();
}

void MotorEmulator::run(const std::atomic<bool>& stop) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  while (!stop && pty_.master >= 0) {
    pollfd p{pty_.master, POLLIN, 0};
    if (::poll(&p, 1, 5) <= 0 || !(p.revents & POLLIN)) continue;
    char buffer[512];
    const ssize_t r = ::read(pty_.master, buffer, sizeof buffer);
    if (r <= 0) continue;
    input_.append(buffer, static_cast<std::size_t>(r));
    std::size_t end;
    while ((end = input_.find_first_of("\r\n")) != std::string::npos) {
      const std::string line = input_.substr(0, end);
      input_.erase(0, end + 1);
      const double now_s = std::chrono::duration<double>(Clock::now() - t0).count();
      std::string reply;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        reply = board_.handle(line, now_s);
      }
      // A reply is a few dozen bytes: the pty takes it whole.
      if (!reply.empty()) (void)!::write(pty_.master, reply.data(), reply.size());
    }
    if (input_.size() > 4096) input_.clear();  // garbage without a terminator
  }
}

}  // namespace osr::urg_emulator
