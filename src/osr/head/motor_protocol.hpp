#pragma once
// The stepper line protocol (docs/hardware.md): one ASCII command line from the host, one
// reply line from the board, both ending in LF (CR LF accepted). Moves are to absolute pulse
// counts, so a command can be sent again after a lost reply without moving twice. Pure: text
// in, values out; the serial side is serial_motor_controller.hpp, the board's side the
// emulator's (urg_emulator/stepper_board.hpp).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace osr::head::motor {

enum class Axis { kPan, kTilt, kRoll };
inline constexpr Axis kAxes[] = {Axis::kPan, Axis::kTilt, Axis::kRoll};
char axis_letter(Axis axis);                   // P, T, R
std::optional<Axis> axis_from_letter(char c);  // nullopt for anything else

enum class CommandKind {
  kVersion,   // VERSION
  kMove,      // MOVE <axis> <pulses>: start a move to an absolute pulse count
  kPosition,  // POS <axis>
  kHome,      // HOME <axis>: run to the home switch, count 0 there
  kLimits,    // LIMITS <axis>: the board's soft limits, pulses
  kStop,      // STOP: all axes decelerate and stop
};

struct Command {
  CommandKind kind = CommandKind::kVersion;
  Axis axis = Axis::kPan;   // all but VERSION and STOP
  std::int64_t pulses = 0;  // MOVE
};

// The board's error codes (ERR <code> <text>).
enum class ErrorCode {
  kUnknownCommand = 1,
  kBadAxis = 2,
  kBadNumber = 3,
  kBeyondLimit = 4,
  kLimitSwitch = 5,
  kNotHomed = 6,
};
const char* error_text(ErrorCode code);

enum class ReplyKind {
  kOk,        // OK: MOVE, HOME, STOP accepted
  kPosition,  // POS <axis> <pulses> IDLE|MOVING
  kLimits,    // LIMITS <axis> <min> <max>
  kVersion,   // VERSION <text>
  kError,     // ERR <code> <text>
};

struct Reply {
  ReplyKind kind = ReplyKind::kOk;
  Axis axis = Axis::kPan;
  std::int64_t pulses = 0;                      // POS
  bool moving = false;                          // POS
  std::int64_t min_pulses = 0, max_pulses = 0;  // LIMITS
  int error = 0;                                // ERR code
  std::string text;                             // VERSION / ERR text
};

// The command line with its LF.
std::string encode(const Command& command);
// A command line as the board reads it (terminator removed); nullopt and `*error` (the
// board's code) when it is not a command.
std::optional<Command> parse_command(std::string_view line, ErrorCode* error);

// The reply line with its LF.
std::string encode(const Reply& reply);
// A reply line (terminator removed); nullopt and `*why` when it is not one (garbage).
std::optional<Reply> parse_reply(std::string_view line, std::string* why);

// True when `reply` is an answer to `command` (the right kind and axis, or an error).
bool answers(const Command& command, const Reply& reply);

}  // namespace osr::head::motor
