#include "osr/urg_emulator/stepper_board.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "osr/core/error.hpp"
#include "osr/urg_emulator/detail/fault_list.hpp"

namespace osr::urg_emulator {

namespace motor = head::motor;

namespace {

std::size_t index(motor::Axis axis) { return static_cast<std::size_t>(axis); }

}  // namespace

std::string MotorFaults::validate() const {
  if (silent_after < 0) return "silent must be >= 0";
  if (!(garbage_rate >= 0 && garbage_rate <= 1)) return "garbage rate must be in [0, 1]";
  if (!(drop_rate >= 0 && drop_rate <= 1)) return "drop rate must be in [0, 1]";
  if (lost_steps < 0 || lost_steps > 100000) return "lost must be in 0 … 100000";
  return {};
}

bool MotorFaults::any() const {
  return silent_after > 0 || garbage_rate > 0 || drop_rate > 0 || lost_steps > 0;
}

MotorFaults parse_motor_faults(std::string_view text, std::string* error) {
  MotorFaults f;
  const auto set = [&f](std::string_view name, double v) {
    if (name == "silent")
      f.silent_after = static_cast<int>(v);
    else if (name == "garbage")
      f.garbage_rate = v;
    else if (name == "drop")
      f.drop_rate = v;
    else if (name == "lost")
      f.lost_steps = static_cast<int>(v);
    else
      return false;
    return true;
  };
  detail::parse_fault_list(text, "motor fault", "silent, garbage, drop, lost", set, error);
  if (error->empty()) *error = f.validate();
  return f;
}

std::string StepperBoardOptions::validate() const {
  if (!(pulses_per_s > 0 && pulses_per_s <= 1e7)) return "pulses_per_s must be in (0, 1e7]";
  for (const AxisLimits& l : limits)
    if (l.min_pulses > l.max_pulses) return "axis limits need min <= max";
  return faults.validate();
}

StepperBoard::StepperBoard(const StepperBoardOptions& options)
    : options_(options), rng_(options.seed) {
  require_valid(options_, "StepperBoard");
}

std::int64_t StepperBoard::position(motor::Axis axis, double now_s) const {
  const Motion& m = axes_[index(axis)];
  const double run = std::max(0.0, now_s - m.start_s) * options_.pulses_per_s;
  const std::int64_t distance = std::llabs(m.to - m.from);
  const std::int64_t done = std::min<std::int64_t>(distance, static_cast<std::int64_t>(run));
  return m.from + (m.to >= m.from ? done : -done);
}

bool StepperBoard::moving(motor::Axis axis, double now_s) const {
  return position(axis, now_s) != axes_[index(axis)].to;
}

void StepperBoard::start_move(motor::Axis axis, std::int64_t to, double now_s) {
  Motion& m = axes_[index(axis)];
  const std::int64_t from = position(axis, now_s);
  // Lost steps: the move ends short by that many pulses (never past its start).
  const std::int64_t lost =
      std::min<std::int64_t>(options_.faults.lost_steps, std::llabs(to - from));
  m = {from, to >= from ? to - lost : to + lost, now_s};
}

motor::Reply StepperBoard::answer(const motor::Command& c, double now_s) {
  motor::Reply r;
  r.axis = c.axis;
  switch (c.kind) {
    case motor::CommandKind::kVersion:
      r.kind = motor::ReplyKind::kVersion;
      r.text = "osr-stepper-emulator 1";
      return r;
    case motor::CommandKind::kMove: {
      const AxisLimits& l = options_.limits[index(c.axis)];
      if (c.pulses < l.min_pulses || c.pulses > l.max_pulses) {
        r.kind = motor::ReplyKind::kError;
        r.error = static_cast<int>(motor::ErrorCode::kBeyondLimit);
        r.text = motor::error_text(motor::ErrorCode::kBeyondLimit);
        return r;
      }
      start_move(c.axis, c.pulses, now_s);
      return r;
    }
    case motor::CommandKind::kHome:
      start_move(c.axis, 0, now_s);
      return r;
    case motor::CommandKind::kStop:
      for (const motor::Axis axis : motor::kAxes) {
        const std::int64_t at = position(axis, now_s);
        axes_[index(axis)] = {at, at, now_s};
      }
      return r;
    case motor::CommandKind::kPosition:
      r.kind = motor::ReplyKind::kPosition;
      r.pulses = position(c.axis, now_s);
      r.moving = moving(c.axis, now_s);
      return r;
    case motor::CommandKind::kLimits:
      r.kind = motor::ReplyKind::kLimits;
      r.min_pulses = options_.limits[index(c.axis)].min_pulses;
      r.max_pulses = options_.limits[index(c.axis)].max_pulses;
      return r;
  }
  return r;
}

std::string StepperBoard::handle(std::string_view line, double now_s) {
  if (line.empty()) return {};
  ++commands_;
  const MotorFaults& f = options_.faults;
  if (f.silent_after > 0 && commands_ > static_cast<std::size_t>(f.silent_after)) return {};
  motor::ErrorCode code{};
  const std::optional<motor::Command> c = motor::parse_command(line, &code);
  motor::Reply r;
  if (!c) {
    r.kind = motor::ReplyKind::kError;
    r.error = static_cast<int>(code);
    r.text = motor::error_text(code);
  } else {
    r = answer(*c, now_s);
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (f.drop_rate > 0 && u(rng_) < f.drop_rate) return {};
  if (f.garbage_rate > 0 && u(rng_) < f.garbage_rate) return "\x7f\x15~POS?Q\x03\n";
  return motor::encode(r);
}

}  // namespace osr::urg_emulator
