#include "osr/head/motor_protocol.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <functional>

#include "osr/head/serial_motor_controller.hpp"

namespace osr::head {
namespace {

using motor::Axis;
using motor::Command;
using motor::CommandKind;
using motor::ReplyKind;

TEST(MotorProtocol, CommandsRoundTrip) {
  const Command commands[] = {
      {CommandKind::kMove, Axis::kTilt, -1234}, {CommandKind::kMove, Axis::kPan, 0},
      {CommandKind::kPosition, Axis::kRoll, 0}, {CommandKind::kHome, Axis::kPan, 0},
      {CommandKind::kLimits, Axis::kTilt, 0},   {CommandKind::kStop, Axis::kPan, 0},
      {CommandKind::kVersion, Axis::kPan, 0}};
  for (const Command& c : commands) {
    std::string line = motor::encode(c);
    ASSERT_EQ(line.back(), '\n');
    line.pop_back();
    motor::ErrorCode code{};
    const auto parsed = motor::parse_command(line, &code);
    ASSERT_TRUE(parsed) << line;
    EXPECT_EQ(parsed->kind, c.kind) << line;
    EXPECT_EQ(parsed->pulses, c.pulses) << line;
    if (c.kind != CommandKind::kStop && c.kind != CommandKind::kVersion) {
      EXPECT_EQ(parsed->axis, c.axis) << line;
    }
  }
  EXPECT_EQ(motor::encode(Command{CommandKind::kMove, Axis::kTilt, -1234}), "MOVE T -1234\n");
}

TEST(MotorProtocol, BadCommandsGetTheirErrorCode) {
  const std::pair<const char*, motor::ErrorCode> cases[] = {
      {"WALK T 3", motor::ErrorCode::kUnknownCommand},
      {"MOVE Q 3", motor::ErrorCode::kBadAxis},
      {"MOVE T", motor::ErrorCode::kBadNumber},
      {"MOVE T 3x", motor::ErrorCode::kBadNumber},
      {"MOVE T +3", motor::ErrorCode::kBadNumber},
      {"MOVE  T 3", motor::ErrorCode::kBadAxis},
      {"POS", motor::ErrorCode::kBadAxis},
      {"STOP now", motor::ErrorCode::kUnknownCommand},
      {"MOVE T 99999999999999", motor::ErrorCode::kBadNumber}};
  for (const auto& [line, expected] : cases) {
    motor::ErrorCode code{};
    EXPECT_FALSE(motor::parse_command(line, &code)) << line;
    EXPECT_EQ(code, expected) << line;
  }
}

TEST(MotorProtocol, RepliesRoundTripAndGarbageIsRefused) {
  motor::Reply pos;
  pos.kind = ReplyKind::kPosition;
  pos.axis = Axis::kRoll;
  pos.pulses = -77;
  pos.moving = true;
  std::string line = motor::encode(pos);
  EXPECT_EQ(line, "POS R -77 MOVING\n");
  line.pop_back();
  std::string why;
  const auto back = motor::parse_reply(line, &why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(back->pulses, -77);
  EXPECT_TRUE(back->moving);
  EXPECT_EQ(back->axis, Axis::kRoll);

  const auto err = motor::parse_reply("ERR 4 beyond limit", &why);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->error, 4);
  EXPECT_EQ(err->text, "beyond limit");
  const auto lim = motor::parse_reply("LIMITS T -500 2000", &why);
  ASSERT_TRUE(lim);
  EXPECT_EQ(lim->min_pulses, -500);
  EXPECT_EQ(lim->max_pulses, 2000);

  for (const char* garbage : {"", "POS T 12", "POS T 12 RUNNING", "POS X 1 IDLE", "OK OK",
                              "\x7f\x15~POS", "LIMITS T 5 1", "ERR x", "POS T 1.5 IDLE"}) {
    EXPECT_FALSE(motor::parse_reply(garbage, &why)) << garbage;
    EXPECT_FALSE(why.empty());
  }
  EXPECT_TRUE(motor::answers({CommandKind::kPosition, Axis::kTilt, 0},
                             *motor::parse_reply("POS T 1 IDLE", &why)));
  EXPECT_FALSE(motor::answers({CommandKind::kPosition, Axis::kPan, 0},
                              *motor::parse_reply("POS T 1 IDLE", &why)));
  EXPECT_FALSE(
      motor::answers({CommandKind::kPosition, Axis::kPan, 0}, *motor::parse_reply("OK", &why)));
}

// A board behind the transport seam: each written line goes to `answer`, whose text is what
// the board sends back (empty: nothing). A read with nothing pending times out at once.
class ScriptedBoard final : public lrf::SerialTransport {
 public:
  std::function<std::string(const std::string& line)> answer;
  std::vector<std::string> written;

  lrf::IoStatus read(char* buffer, std::size_t max, std::chrono::milliseconds,
                     std::size_t* got) override {
    *got = std::min(max, pending_.size());
    if (*got == 0) return lrf::IoStatus::kTimeout;
    pending_.copy(buffer, *got);
    pending_.erase(0, *got);
    return lrf::IoStatus::kOk;
  }
  lrf::IoStatus write(std::string_view bytes, std::chrono::milliseconds) override {
    written.emplace_back(bytes);
    pending_ += answer(std::string(bytes.substr(0, bytes.size() - 1)));
    return lrf::IoStatus::kOk;
  }
  void discard_input() override { pending_.clear(); }
  std::string name() const override { return "scripted-board"; }

 private:
  std::string pending_;
};

struct ControllerWithBoard {
  ScriptedBoard* board = nullptr;
  std::unique_ptr<SerialMotorController> controller;
  std::vector<FaultReport> faults;
};

ControllerWithBoard make_controller(std::function<std::string(const std::string&)> answer) {
  ControllerWithBoard out;
  auto board = std::make_unique<ScriptedBoard>();
  board->answer = std::move(answer);
  out.board = board.get();
  SerialMotorOptions o;
  o.device = "scripted";
  o.reply_timeout_s = 0.01;
  out.controller = std::make_unique<SerialMotorController>(o, [&board](std::string*) {
    return std::unique_ptr<lrf::SerialTransport>(std::move(board));
  });
  return out;
}

TEST(SerialMotorController, RetriesLostAndGarbledRepliesThenGivesUp) {
  int calls = 0;
  auto c = make_controller([&](const std::string& line) -> std::string {
    ++calls;
    if (calls == 1) return "";                    // lost
    if (calls == 2) return "\x7fgarbage\n";       // garbled
    if (calls == 3) return "POS P 5 IDLE\nOK\n";  // a stale line first, then the answer
    return line.rfind("POS", 0) == 0 ? "POS " + line.substr(4) + " 9 IDLE\n" : "OK\n";
  });
  std::vector<FaultReport> faults;
  c.controller->set_fault_handler([&](const FaultReport& f) { faults.push_back(f); });
  c.controller->move_to({1, 2, 3});  // MOVE P answered on the third try
  EXPECT_EQ(c.board->written.size(), 5u);
  EXPECT_EQ(c.board->written[0], "MOVE P 1\n");
  EXPECT_EQ(c.board->written[2], "MOVE P 1\n");
  ASSERT_EQ(faults.size(), 2u);
  EXPECT_NE(faults[0].detail.find("no reply to 'MOVE P 1'"), std::string::npos);
  EXPECT_NE(faults[1].detail.find("garbled reply"), std::string::npos);
  const MotorState s = c.controller->state();
  EXPECT_EQ(s.pulses.tilt, 9);
  EXPECT_FALSE(s.moving);

  auto silent = make_controller([](const std::string&) { return std::string(); });
  try {
    silent.controller->state();
    FAIL() << "a silent board must be a HardwareFault";
  } catch (const HardwareFault& e) {
    EXPECT_EQ(e.source(), FaultSource::kMotor);
    EXPECT_NE(std::string(e.what()).find("no reply to 'POS P' after 3 tries"), std::string::npos);
  }
  EXPECT_EQ(silent.board->written.size(), 3u);
}

TEST(SerialMotorController, AnErrorReplyIsAFaultAtOnce) {
  auto c = make_controller([](const std::string&) { return std::string("ERR 4 beyond limit\n"); });
  try {
    c.controller->move_to({0, 99999, 0});
    FAIL();
  } catch (const HardwareFault& e) {
    EXPECT_NE(std::string(e.what()).find("ERR 4 beyond limit"), std::string::npos);
  }
  EXPECT_EQ(c.board->written.size(), 1u);  // not retried
}

TEST(SerialMotorController, BadOptionsAndAMissingPort) {
  SerialMotorOptions o;
  o.tries = 0;
  EXPECT_THROW(SerialMotorController{o}, InvalidOptions);
  o = {};
  o.device = "/nonexistent/ttyUSB9";
  EXPECT_THROW(SerialMotorController{o}, HardwareFault);
}

}  // namespace
}  // namespace osr::head
