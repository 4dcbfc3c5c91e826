// Every public entry point of `urg_emulator` that takes options: bad options are an
// osr::InvalidOptions naming the constructor, never a crash or a std::invalid_argument
// (docs/errors.md). Nothing is opened: the checks come first.

#include <gtest/gtest.h>

#include <limits>

#include "osr/core/error.hpp"
#include "osr/sim/scene.hpp"
#include "osr/synthetic/synthetic_room.hpp"
#include "osr/urg_emulator/emulated_head.hpp"
#include "osr/urg_emulator/pty_emulator.hpp"
#include "osr/urg_emulator/simulated_scene_source.hpp"
#include "osr/urg_emulator/stepper_board.hpp"
#include "osr/urg_emulator/urg_protocol.hpp"

namespace osr::urg_emulator {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(UrgEmulatorBadOptionsTest, SyntheticRoomWithBadOptionsIsInvalidOptions) {
  synthetic::SyntheticRoomOptions o;
  o.dropout_rate = 2;
  EXPECT_THROW(synthetic::SyntheticRoom{o}, InvalidOptions);
  o = {};
  o.noise_sigma_m = kNaN;
  EXPECT_THROW(synthetic::SyntheticRoom{o}, InvalidOptions);
}

TEST(UrgEmulatorBadOptionsTest, PtyEmulatorWithBadOptionsIsInvalidOptions) {
  synthetic::SyntheticRoom room;
  PtyEmulatorOptions o;
  o.scan_period_s = 0;
  EXPECT_THROW(PtyEmulator(o, room), InvalidOptions);
  o = {};
  o.faults.checksum_error_rate = -0.1;
  EXPECT_THROW(PtyEmulator(o, room), InvalidOptions);
  UrgParameters urg;
  urg.first_step = urg.front_step + 1;
  EXPECT_THROW(PtyEmulator(PtyEmulatorOptions{}, room, urg), InvalidOptions);
}

TEST(UrgEmulatorBadOptionsTest, ProtocolWithBadParametersIsInvalidOptions) {
  synthetic::SyntheticRoom room;
  UrgParameters urg;
  urg.angular_resolution = 0;
  EXPECT_THROW(UrgProtocol(urg, UrgIdentity{}, room), InvalidOptions);
}

TEST(UrgEmulatorBadOptionsTest, SimulatedSceneSourceWithABadModelIsInvalidOptions) {
  sim::UrgErrorModel model;
  model.pose_interval_steps = 0;
  EXPECT_THROW(SimulatedSceneSource(sim::make_named_scene("empty", 1), {}, {}, model),
               InvalidOptions);
  geometry::HeadKinematics head;
  head.roll.microsteps = 0;
  EXPECT_THROW(SimulatedSceneSource(sim::make_named_scene("empty", 1), head, {}), InvalidOptions);
}

TEST(UrgEmulatorBadOptionsTest, StepperBoardAndEmulatedHardwareWithBadOptions) {
  StepperBoardOptions board;
  board.limits[1] = {10, -10};
  EXPECT_THROW(StepperBoard{board}, InvalidOptions);
  board = {};
  board.faults.garbage_rate = kNaN;
  EXPECT_THROW(StepperBoard{board}, InvalidOptions);
  EmulatedHeadOptions head;
  head.scene = "moon";  // checked before anything is rendered or opened
  EXPECT_THROW(EmulatedHardware(geometry::HeadGeometry{}, head), InvalidOptions);
  head = {};
  head.cameras.max_reopens = -1;
  EXPECT_THROW(EmulatedHardware(geometry::HeadGeometry{}, head), InvalidOptions);
}

}  // namespace
}  // namespace osr::urg_emulator
