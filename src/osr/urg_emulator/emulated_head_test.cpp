// The hardware head end to end on emulated devices: the URG-04LX and the stepper board on
// ptys, two cameras as image folders, driven by the same HardwareHead and run loop a real
// head uses.
#include "osr/urg_emulator/emulated_head.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "osr/head/head_run.hpp"
#include "osr/sim/simulated_head.hpp"

namespace osr::urg_emulator {
namespace {

EmulatedHeadOptions fast_options() {
  EmulatedHeadOptions o;
  o.frames = 8;
  o.image_width = 96;
  o.urg_period_s = 0.01;
  o.motor.reply_timeout_s = 0.05;
  o.urg.reply_timeout_s = 0.3;
  o.urg.scan_timeout_s = 0.3;
  return o;
}

head::HeadRunOptions run_options(int frames, int frames_per_sweep) {
  head::HeadRunOptions o;
  o.max_frames = frames;
  o.max_seconds = 20;
  o.frames_per_sweep = frames_per_sweep;
  o.sweep = {0.1, 0.4, 4};
  return o;
}

bool has_fault(const std::vector<head::FaultReport>& faults, head::FaultSource source,
               const std::string& text, bool recovered) {
  return std::any_of(faults.begin(), faults.end(), [&](const head::FaultReport& f) {
    return f.source == source && f.recovered == recovered &&
           f.detail.find(text) != std::string::npos;
  });
}

TEST(EmulatedHead, GrabsFramesAndTakesTiltScansAtTheCommandedAngles) {
  EmulatedHardware hw(geometry::HeadGeometry{}, fast_options());
  auto head = hw.make_head();
  std::vector<lrf::RawTiltScan> sweeps;
  const head::HeadRunReport r = head::run_head(
      *head, run_options(6, 3), {}, [&](const lrf::RawTiltScan& s) { sweeps.push_back(s); });
  EXPECT_EQ(r.frames, 6);
  EXPECT_EQ(r.tilt_scans, 2);
  EXPECT_EQ(r.scans, 8);
  EXPECT_EQ(r.stopped_by, "max_frames");
  EXPECT_TRUE(r.faults.empty());
  ASSERT_EQ(sweeps.size(), 2u);
  const geometry::MotorAxis& tilt = hw.geometry().kinematics.tilt;
  const double pulse = std::abs(tilt.angle_from_pulses(1) - tilt.angle_from_pulses(0));
  for (const lrf::RawTiltScan& s : sweeps) {
    ASSERT_EQ(s.lines.size(), 4u);
    EXPECT_EQ(s.first_step, 44);
    EXPECT_EQ(s.last_step, 725);
    for (std::size_t j = 0; j < 4; ++j) {
      const lrf::RawScanLine& line = s.lines[j];
      EXPECT_EQ(line.ranges_mm.size(), 682u);
      EXPECT_NEAR(line.tilt_start, 0.1 + 0.1 * j, pulse);  // the motors' counts, not a guess
      EXPECT_EQ(line.tilt_start, line.tilt_end);           // stepped: still during the scan
      // The URG's own clock orders the lines, one mirror turn or more apart.
      if (j > 0) {
        EXPECT_GE(line.time_s - s.lines[j - 1].time_s, 0.0099);
      }
    }
  }
}

TEST(EmulatedHead, MotorThatStopsAnsweringMidSweepEndsTheRunCleanly) {
  EmulatedHeadOptions o = fast_options();
  o.motor_faults.silent_after = 30;  // 3 polls at the start; a line takes 9 or more commands
  EmulatedHardware hw(geometry::HeadGeometry{}, o);
  auto head = hw.make_head();
  int sweeps_handed_on = 0;
  const head::HeadRunReport r = head::run_head(
      *head, run_options(6, 2), {}, [&](const lrf::RawTiltScan&) { ++sweeps_handed_on; });
  EXPECT_EQ(r.frames, 2);
  EXPECT_EQ(r.tilt_scans, 0);  // the broken sweep is dropped whole
  EXPECT_EQ(r.scans, 0);
  EXPECT_EQ(sweeps_handed_on, 0);
  EXPECT_TRUE(has_fault(r.faults, head::FaultSource::kMotor, "no reply", false));
  EXPECT_TRUE(has_fault(head->faults(), head::FaultSource::kMotor, "sending it again", true));
}

TEST(EmulatedHead, LostStepsAreMovedAgainThenReported) {
  EmulatedHeadOptions o = fast_options();
  o.motor_faults.lost_steps = 2;
  EmulatedHardware hw(geometry::HeadGeometry{}, o);
  auto head = hw.make_head();
  const head::HeadRunReport r = head::run_head(*head, run_options(4, 1));
  EXPECT_EQ(r.tilt_scans, 0);
  EXPECT_TRUE(has_fault(r.faults, head::FaultSource::kMotor, "lost steps", false));
  EXPECT_TRUE(has_fault(head->faults(), head::FaultSource::kMotor, "moving again", true));
}

TEST(EmulatedHead, FrozenCameraIsReportedAndThePairReopened) {
  EmulatedHeadOptions o = fast_options();
  o.camera_freeze_at = 2;  // the right camera repeats frame 2 from frame 2 on
  o.cameras.frozen_frames = 3;
  EmulatedHardware hw(geometry::HeadGeometry{}, o);
  auto head = hw.make_head();
  const head::HeadRunReport r = head::run_head(*head, run_options(7, 0));
  EXPECT_EQ(r.frames, 7);  // recovered: the run goes on after each re-open
  EXPECT_EQ(r.stopped_by, "max_frames");
  EXPECT_TRUE(r.faults.empty());  // nothing unrecovered
  EXPECT_TRUE(has_fault(head->faults(), head::FaultSource::kCamera, "frozen (3 identical", true));
}

TEST(EmulatedHead, RecordingsEndTheRunAtTheirEnd) {
  EmulatedHeadOptions o = fast_options();
  o.frames = 3;
  EmulatedHardware hw(geometry::HeadGeometry{}, o);
  auto head = hw.make_head();
  const head::HeadRunReport r = head::run_head(*head, run_options(0, 0));
  EXPECT_EQ(r.frames, 3);
  EXPECT_NE(r.stopped_by.find("end of input"), std::string::npos) << r.stopped_by;
  EXPECT_TRUE(r.faults.empty());
}

}  // namespace
}  // namespace osr::urg_emulator
