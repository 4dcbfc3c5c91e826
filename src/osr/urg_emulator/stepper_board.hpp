#pragma once
// A stepper controller board's side of the line protocol (head/motor_protocol.hpp,
// docs/hardware.md), with time passed in and no I/O: three axes that run at a constant pulse
// rate to absolute targets within soft limits, with faults on demand — a board that stops
// answering, garbage instead of a reply, replies lost now and then, moves that end short
// (lost steps, as a board with stall detection reports them).

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>

#include "osr/head/motor_protocol.hpp"

namespace osr::urg_emulator {

struct MotorFaults {
  int silent_after = 0;     // 0 = never; else no reply at all after this many commands
  double garbage_rate = 0;  // probability that a reply is replaced by noise
  double drop_rate = 0;     // probability that a reply is lost
  int lost_steps = 0;       // pulses every move ends short of its target
  std::string validate() const;
  bool any() const;
};
// "silent=40,garbage=0.1,drop=0.05,lost=3" (any subset, or "none"); empty `*error` on success.
MotorFaults parse_motor_faults(std::string_view text, std::string* error);

struct AxisLimits {
  std::int64_t min_pulses = -100000;
  std::int64_t max_pulses = 100000;
};

struct StepperBoardOptions {
  double pulses_per_s = 40000;       // every axis's constant rate
  std::array<AxisLimits, 3> limits;  // pan, tilt, roll
  MotorFaults faults;
  std::uint64_t seed = 1;  // of the random faults
  std::string validate() const;
};

class StepperBoard {
 public:
  explicit StepperBoard(const StepperBoardOptions& options = {});
  // The reply bytes to one command line (terminator removed) received at `now_s`; empty when
  // the board does not answer.
  std::string handle(std::string_view line, double now_s);
  // An axis's count at `now_s`, and whether it still moves.
  std::int64_t position(head::motor::Axis axis, double now_s) const;
  bool moving(head::motor::Axis axis, double now_s) const;
  std::size_t commands() const { return commands_; }

 private:
  struct Motion {
    std::int64_t from = 0, to = 0;
    double start_s = 0;
  };
  head::motor::Reply answer(const head::motor::Command& c, double now_s);
  void start_move(head::motor::Axis axis, std::int64_t to, double now_s);

  StepperBoardOptions options_;
  std::array<Motion, 3> axes_{};
  std::mt19937_64 rng_;
  std::size_t commands_ = 0;
};

}  // namespace osr::urg_emulator
