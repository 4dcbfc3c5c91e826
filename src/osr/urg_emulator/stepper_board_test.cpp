#include "osr/urg_emulator/stepper_board.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "osr/head/serial_motor_controller.hpp"
#include "osr/urg_emulator/motor_emulator.hpp"

namespace osr::urg_emulator {
namespace {

using head::motor::Axis;

StepperBoardOptions board_options(MotorFaults faults = {}) {
  StepperBoardOptions o;
  o.pulses_per_s = 1000;  // a pulse per millisecond: times in the tests read as counts
  o.limits[1] = {-500, 2000};
  o.faults = faults;
  return o;
}

TEST(StepperBoard, MovesAtItsRateToAbsoluteTargets) {
  StepperBoard board(board_options());
  EXPECT_EQ(board.handle("MOVE T 1000", 0.0), "OK\n");
  EXPECT_EQ(board.handle("POS T", 0.25), "POS T 250 MOVING\n");
  EXPECT_EQ(board.handle("POS T", 1.5), "POS T 1000 IDLE\n");
  // Sent again (a lost reply), the same target does not move twice.
  EXPECT_EQ(board.handle("MOVE T 1000", 1.6), "OK\n");
  EXPECT_EQ(board.handle("POS T", 1.7), "POS T 1000 IDLE\n");
  EXPECT_EQ(board.handle("HOME T", 2.0), "OK\n");
  EXPECT_EQ(board.handle("POS T", 4.0), "POS T 0 IDLE\n");
}

TEST(StepperBoard, RefusesWhatItCannotDo) {
  StepperBoard board(board_options());
  EXPECT_EQ(board.handle("MOVE T 2001", 0.0), "ERR 4 beyond limit\n");
  EXPECT_EQ(board.handle("MOVE X 1", 0.0), "ERR 2 bad axis\n");
  EXPECT_EQ(board.handle("MOVE T 1e3", 0.0), "ERR 3 bad number\n");
  EXPECT_EQ(board.handle("JUMP", 0.0), "ERR 1 unknown command\n");
  EXPECT_EQ(board.handle("LIMITS T", 0.0), "LIMITS T -500 2000\n");
  EXPECT_EQ(board.handle("POS T", 0.0), "POS T 0 IDLE\n");  // nothing moved
}

TEST(StepperBoard, FaultsOnDemand) {
  MotorFaults silent;
  silent.silent_after = 2;
  StepperBoard quiet(board_options(silent));
  EXPECT_FALSE(quiet.handle("POS P", 0).empty());
  EXPECT_FALSE(quiet.handle("POS P", 0).empty());
  EXPECT_TRUE(quiet.handle("POS P", 0).empty());

  MotorFaults lost;
  lost.lost_steps = 7;
  StepperBoard slipping(board_options(lost));
  slipping.handle("MOVE T -300", 0.0);
  EXPECT_EQ(slipping.handle("POS T", 1.0), "POS T -293 IDLE\n");

  MotorFaults garbage;
  garbage.garbage_rate = 1.0;
  StepperBoard noisy(board_options(garbage));
  std::string why;
  const std::string reply = noisy.handle("POS T", 0.0);
  EXPECT_FALSE(head::motor::parse_reply(reply.substr(0, reply.size() - 1), &why));

  std::string error;
  const MotorFaults parsed = parse_motor_faults("silent=40,garbage=0.1,drop=0.05,lost=3", &error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(parsed.silent_after, 40);
  EXPECT_EQ(parsed.lost_steps, 3);
  parse_motor_faults("stall=3", &error);
  EXPECT_NE(error.find("unknown motor fault"), std::string::npos);
  parse_motor_faults("garbage=2", &error);
  EXPECT_NE(error.find("garbage"), std::string::npos);
}

// The real controller over a real pty, against the emulator's board.
TEST(MotorEmulator, SerialControllerDrivesTheBoardOverAPty) {
  MotorEmulator emulator(board_options());
  const std::string path = emulator.open();
  std::atomic<bool> stop{false};
  std::thread server([&] { emulator.run(stop); });
  {
    head::SerialMotorOptions o;
    o.device = path;
    head::SerialMotorController board(o);
    EXPECT_EQ(board.version(), "osr-stepper-emulator 1");
    board.move_to({30, -40, 50});
    head::MotorState s = board.state();
    for (int k = 0; k < 200 && s.moving; ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      s = board.state();
    }
    EXPECT_FALSE(s.moving);
    EXPECT_EQ(s.pulses.pan, 30);
    EXPECT_EQ(s.pulses.tilt, -40);
    EXPECT_EQ(s.pulses.roll, 50);
    EXPECT_THROW(board.move_to({0, 5000, 0}), head::HardwareFault);  // beyond the tilt limit
  }
  stop = true;
  server.join();
}

}  // namespace
}  // namespace osr::urg_emulator
