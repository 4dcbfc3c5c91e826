// Every public entry point of `head` that takes options: bad options are an osr::InvalidOptions
// naming the entry point (docs/errors.md), before any device is touched.

#include <gtest/gtest.h>

#include <limits>

#include "osr/core/error_test_util.hpp"
#include "osr/head/hardware_head.hpp"
#include "osr/head/head_run.hpp"
#include "osr/head/serial_motor_controller.hpp"
#include "osr/head/stereo_camera.hpp"

namespace osr::head {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(HeadBadOptionsTest, SerialMotorControllerNamesItself) {
  SerialMotorOptions o;
  o.reply_timeout_s = kNaN;
  const std::string why = invalid_options_message([&] { SerialMotorController c(o); });
  EXPECT_NE(why.find("SerialMotorController"), std::string::npos) << why;
  EXPECT_NE(why.find("reply_timeout_s"), std::string::npos) << why;
  o = {};
  o.baud = 1234;
  EXPECT_NE(invalid_options_message([&] { SerialMotorController c(o); }).find("baud"),
            std::string::npos);
}

TEST(HeadBadOptionsTest, StereoCameraChecksItsOptionsBeforeOpening) {
  StereoCameraOptions o;
  o.frozen_frames = 1;
  const std::string why = invalid_options_message([&] {
    StereoCamera c(std::make_unique<VideoCamera>("/nonexistent"),
                   std::make_unique<VideoCamera>("/nonexistent"), o);
  });
  EXPECT_NE(why.find("StereoCamera"), std::string::npos) << why;
  EXPECT_NE(why.find("frozen_frames"), std::string::npos) << why;
}

TEST(HeadBadOptionsTest, RunOptionsAndHardwareHeadOptionsSayWhatIsWrong) {
  HeadRunOptions run;
  run.max_seconds = 0;
  EXPECT_NE(run.validate().find("max_seconds"), std::string::npos);
  run = {};
  run.sweep.lines = 1;
  EXPECT_NE(run.validate().find("2 lines"), std::string::npos);
  HardwareHeadOptions hw;
  hw.move_tries = 0;
  EXPECT_NE(hw.validate().find("move_tries"), std::string::npos);
  hw = {};
  hw.poll_s = kNaN;
  EXPECT_NE(hw.validate().find("poll_s"), std::string::npos);
}

}  // namespace
}  // namespace osr::head
