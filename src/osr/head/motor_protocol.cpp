#include "osr/head/motor_protocol.hpp"

#include <charconv>
#include <vector>

namespace osr::head::motor {
namespace {

// The words of a line split at single spaces; empty words (two spaces) are kept, so that a
// line with stray spaces does not parse.
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t space = line.find(' ', start);
    out.push_back(line.substr(start, space - start));
    if (space == std::string_view::npos) return out;
    start = space + 1;
  }
}

bool parse_int(std::string_view text, std::int64_t* value) {
  if (text.empty() || text.size() > 12) return false;
  const char* first = text.data();
  if (*first == '+') return false;
  const auto [end, ec] = std::from_chars(first, first + text.size(), *value);
  return ec == std::errc() && end == first + text.size();
}

std::optional<Axis> axis_word(std::string_view w) {
  return w.size() == 1 ? axis_from_letter(w[0]) : std::nullopt;
}

bool printable(std::string_view line) {
  for (const char c : line)
    if (c < 0x20 || c > 0x7E) return false;
  return true;
}

}  // namespace

char axis_letter(Axis axis) {
  switch (axis) {
    case Axis::kPan:
      return 'P';
    case Axis::kTilt:
      return 'T';
    case Axis::kRoll:
      return 'R';
  }
  return '?';
}

std::optional<Axis> axis_from_letter(char c) {
  if (c == 'P') return Axis::kPan;
  if (c == 'T') return Axis::kTilt;
  if (c == 'R') return Axis::kRoll;
  return std::nullopt;
}

const char* error_text(ErrorCode code) {
  switch (code) {
    case ErrorCode::kUnknownCommand:
      return "unknown command";
    case ErrorCode::kBadAxis:
      return "bad axis";
    case ErrorCode::kBadNumber:
      return "bad number";
    case ErrorCode::kBeyondLimit:
      return "beyond limit";
    case ErrorCode::kLimitSwitch:
      return "limit switch";
    case ErrorCode::kNotHomed:
      return "not homed";
  }
  return "error";
}

std::string encode(const Command& c) {
  const std::string axis(1, axis_letter(c.axis));
  switch (c.kind) {
    case CommandKind::kVersion:
      return "VERSION\n";
    case CommandKind::kMove:
      return "MOVE " + axis + " " + std::to_string(c.pulses) + "\n";
    case CommandKind::kPosition:
      return "POS " + axis + "\n";
    case CommandKind::kHome:
      return "HOME " + axis + "\n";
    case CommandKind::kLimits:
      return "LIMITS " + axis + "\n";
    case CommandKind::kStop:
      return "STOP\n";
  }
  return "\n";
}

std::optional<Command> parse_command(std::string_view line, ErrorCode* error) {
  const std::vector<std::string_view> w = words(line);
  Command c;
  auto fail = [&](ErrorCode code) -> std::optional<Command> {
    *error = code;
    return std::nullopt;
  };
  if (w[0] == "VERSION" || w[0] == "STOP") {
    if (w.size() != 1) return fail(ErrorCode::kUnknownCommand);
    c.kind = w[0] == "STOP" ? CommandKind::kStop : CommandKind::kVersion;
    return c;
  }
  if (w[0] == "MOVE")
    c.kind = CommandKind::kMove;
  else if (w[0] == "POS")
    c.kind = CommandKind::kPosition;
  else if (w[0] == "HOME")
    c.kind = CommandKind::kHome;
  else if (w[0] == "LIMITS")
    c.kind = CommandKind::kLimits;
  else
    return fail(ErrorCode::kUnknownCommand);
  const std::size_t expected = c.kind == CommandKind::kMove ? 3 : 2;
  if (w.size() < 2) return fail(ErrorCode::kBadAxis);
  const std::optional<Axis> axis = axis_word(w[1]);
  if (!axis) return fail(ErrorCode::kBadAxis);
  c.axis = *axis;
  if (w.size() != expected) return fail(ErrorCode::kBadNumber);
  if (c.kind == CommandKind::kMove && !parse_int(w[2], &c.pulses))
    return fail(ErrorCode::kBadNumber);
  return c;
}

std::string encode(const Reply& r) {
  const std::string axis(1, axis_letter(r.axis));
  switch (r.kind) {
    case ReplyKind::kOk:
      return "OK\n";
    case ReplyKind::kPosition:
      return "POS " + axis + " " + std::to_string(r.pulses) + (r.moving ? " MOVING\n" : " IDLE\n");
    case ReplyKind::kLimits:
      return "LIMITS " + axis + " " + std::to_string(r.min_pulses) + " " +
             std::to_string(r.max_pulses) + "\n";
    case ReplyKind::kVersion:
      return "VERSION " + r.text + "\n";
    case ReplyKind::kError:
      return "ERR " + std::to_string(r.error) + " " + r.text + "\n";
  }
  return "\n";
}

std::optional<Reply> parse_reply(std::string_view line, std::string* why) {
  auto fail = [&](const std::string& what) -> std::optional<Reply> {
    *why = what;
    return std::nullopt;
  };
  if (line.empty()) return fail("empty reply");
  if (!printable(line)) return fail("reply holds non-printable bytes");
  const std::vector<std::string_view> w = words(line);
  Reply r;
  if (w[0] == "OK" && w.size() == 1) return r;
  if (w[0] == "VERSION" && w.size() >= 2) {
    r.kind = ReplyKind::kVersion;
    r.text = std::string(line.substr(8));
    return r;
  }
  if (w[0] == "ERR" && w.size() >= 2) {
    std::int64_t code = 0;
    if (!parse_int(w[1], &code) || code < 1 || code > 99) return fail("ERR without a code");
    r.kind = ReplyKind::kError;
    r.error = static_cast<int>(code);
    const std::size_t text_at = 4 + w[1].size() + 1;
    r.text = text_at < line.size() ? std::string(line.substr(text_at)) : "";
    return r;
  }
  if ((w[0] == "POS" && w.size() == 4) || (w[0] == "LIMITS" && w.size() == 4)) {
    const std::optional<Axis> axis = axis_word(w[1]);
    if (!axis) return fail("reply names no axis");
    r.axis = *axis;
    if (w[0] == "POS") {
      r.kind = ReplyKind::kPosition;
      if (!parse_int(w[2], &r.pulses)) return fail("POS without a pulse count");
      if (w[3] != "IDLE" && w[3] != "MOVING") return fail("POS state is not IDLE or MOVING");
      r.moving = w[3] == "MOVING";
      return r;
    }
    r.kind = ReplyKind::kLimits;
    if (!parse_int(w[2], &r.min_pulses) || !parse_int(w[3], &r.max_pulses) ||
        r.min_pulses > r.max_pulses)
      return fail("LIMITS without min <= max");
    return r;
  }
  return fail("not a reply: '" + std::string(line.substr(0, 40)) + "'");
}

bool answers(const Command& c, const Reply& r) {
  switch (r.kind) {
    case ReplyKind::kError:
      return true;
    case ReplyKind::kOk:
      return c.kind == CommandKind::kMove || c.kind == CommandKind::kHome ||
             c.kind == CommandKind::kStop;
    case ReplyKind::kPosition:
      return c.kind == CommandKind::kPosition && c.axis == r.axis;
    case ReplyKind::kLimits:
      return c.kind == CommandKind::kLimits && c.axis == r.axis;
    case ReplyKind::kVersion:
      return c.kind == CommandKind::kVersion;
  }
  return false;
}

}  // namespace osr::head::motor
