#include "osr/head/serial_motor_controller.hpp"

#include <cmath>

namespace osr::head {
namespace {

std::chrono::milliseconds ms(double s) {
  return std::chrono::milliseconds(static_cast<long long>(std::ceil(s * 1000.0)));
}

std::string command_text(const motor::Command& c) {
  std::string line = motor::encode(c);
  line.pop_back();
  return line;
}

}  // namespace

std::string SerialMotorOptions::validate() const {
  if (device.empty()) return "device must be given";
  if (!(reply_timeout_s > 0 && reply_timeout_s <= 10)) return "reply_timeout_s must be in (0, 10]";
  if (tries < 1 || tries > 100) return "tries must be in 1 … 100";
  return lrf::SerialPortOptions{baud}.validate();
}

SerialMotorController::SerialMotorController(const SerialMotorOptions& options)
    : SerialMotorController(options, [options](std::string* error) {
        return std::unique_ptr<lrf::SerialTransport>(
            lrf::SerialPort::open(options.device, {options.baud}, error));
      }) {}

SerialMotorController::SerialMotorController(const SerialMotorOptions& options,
                                             const Opener& opener)
    : options_(options) {
  require_valid(options_, "SerialMotorController");
  std::string error;
  port_ = opener(&error);
  if (!port_) throw HardwareFault(FaultSource::kMotor, error);
}

std::optional<std::string> SerialMotorController::read_line(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const std::size_t end = input_.find('\n');
    if (end != std::string::npos) {
      std::string line = input_.substr(0, end);
      input_.erase(0, end + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    if (input_.size() > 4096) input_.clear();  // garbage without a terminator
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    char buffer[256];
    std::size_t got = 0;
    if (port_->read(buffer, sizeof buffer, left, &got) != lrf::IoStatus::kOk) return std::nullopt;
    input_.append(buffer, got);
  }
}

motor::Reply SerialMotorController::transact(const motor::Command& command) {
  const std::string line = motor::encode(command);
  std::string last_problem;
  for (int attempt = 1; attempt <= options_.tries; ++attempt) {
    if (attempt > 1) {
      report(port_->name() + ": " + last_problem + " to '" + command_text(command) +
             "', sending it again");
      port_->discard_input();
      input_.clear();
    }
    if (port_->write(line, ms(options_.reply_timeout_s)) != lrf::IoStatus::kOk) {
      last_problem = "cannot write";
      continue;
    }
    // Lines that answer something else (a late reply to an earlier try) are skipped.
    while (true) {
      const std::optional<std::string> text = read_line(ms(options_.reply_timeout_s));
      if (!text) {
        last_problem = "no reply";
        break;
      }
      std::string why;
      const std::optional<motor::Reply> reply = motor::parse_reply(*text, &why);
      if (!reply) {
        last_problem = "garbled reply (" + why + ")";
        break;
      }
      if (!motor::answers(command, *reply)) continue;
      if (reply->kind == motor::ReplyKind::kError)
        throw HardwareFault(FaultSource::kMotor,
                            port_->name() + ": '" + command_text(command) + "' refused: ERR " +
                                std::to_string(reply->error) + " " + reply->text);
      return *reply;
    }
  }
  throw HardwareFault(FaultSource::kMotor, port_->name() + ": " + last_problem + " to '" +
                                               command_text(command) + "' after " +
                                               std::to_string(options_.tries) + " tries");
}

void SerialMotorController::move_to(const geometry::MotorPulses& target) {
  const std::int64_t counts[] = {target.pan, target.tilt, target.roll};
  for (int k = 0; k < 3; ++k) transact({motor::CommandKind::kMove, motor::kAxes[k], counts[k]});
}

MotorState SerialMotorController::state() {
  MotorState s;
  std::int64_t* counts[] = {&s.pulses.pan, &s.pulses.tilt, &s.pulses.roll};
  for (int k = 0; k < 3; ++k) {
    const motor::Reply r = transact({motor::CommandKind::kPosition, motor::kAxes[k], 0});
    *counts[k] = r.pulses;
    s.moving = s.moving || r.moving;
  }
  return s;
}

void SerialMotorController::home() {
  for (const motor::Axis axis : motor::kAxes) transact({motor::CommandKind::kHome, axis, 0});
}

void SerialMotorController::stop() noexcept {
  // One try, no reply awaited: the way out of a fault must not hang on a silent board.
  port_->write(motor::encode(motor::Command{motor::CommandKind::kStop}), ms(0.05));
}

std::string SerialMotorController::version() {
  return transact({motor::CommandKind::kVersion}).text;
}

}  // namespace osr::head
