#include "osr/head/sensor_head.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace osr::head {
namespace {

// A head that records what it is asked to do: moves within a tilt range, scans stamped with
// the angles they were taken at, a clock that one scan period advances.
class FakeSensorHead final : public SensorHead {
 public:
  static constexpr Duration kScanPeriod = std::chrono::milliseconds(100);

  explicit FakeSensorHead(double tilt_min = -0.5, double tilt_max = 1.0)
      : tilt_min_(tilt_min), tilt_max_(tilt_max) {
    urg_.first_step = 100;  // not the defaults, to see that the sweep uses the head's
    urg_.last_step = 600;
  }

  const geometry::HeadGeometry& geometry() const override { return geometry_; }
  const UrgParameters& urg() const override { return urg_; }
  Duration now() const override { return now_; }
  void wait(Duration d) override { now_ += d; }
  geometry::MotorAngles angles() const override { return angles_; }
  std::optional<Duration> move_to(const geometry::MotorAngles& target) override {
    moves.push_back(target);
    if (target.beta < tilt_min_ || target.beta > tilt_max_) return std::nullopt;
    angles_ = target;
    return Duration{0};
  }
  StereoFrame grab_stereo() override { return {}; }
  lrf::RawScanLine scan() override {
    lrf::RawScanLine line;
    line.time_s = to_seconds(now_);
    line.pan = angles_.alpha;
    line.tilt_start = line.tilt_end = angles_.beta;
    line.roll = angles_.gamma;
    line.ranges_mm.assign(static_cast<std::size_t>(urg_.last_step - urg_.first_step + 1),
                          static_cast<std::uint16_t>(1000 + scans));
    ++scans;
    now_ += kScanPeriod;
    return line;
  }

  void set_angles(const geometry::MotorAngles& a) { angles_ = a; }

  std::vector<geometry::MotorAngles> moves;  // every move asked for, in order
  int scans = 0;                             // scans taken

 private:
  geometry::HeadGeometry geometry_;
  UrgParameters urg_;
  geometry::MotorAngles angles_;
  Duration now_{0};
  double tilt_min_, tilt_max_;
};

// The message of the error `f` throws, or "(no error)".
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

constexpr double kAngleTol = 1e-12;  // rad: β_j is one multiply-add from the ends

TEST(SensorHeadTest, TiltSweepStepsEvenlyFromStartToEndInclusive) {
  FakeSensorHead head;
  const TiltSweep sweep{0.1, 0.5, 5};
  const lrf::RawTiltScan raw = tilt_scan(head, sweep);
  ASSERT_EQ(raw.lines.size(), 5u);
  for (int j = 0; j < 5; ++j) {
    EXPECT_NEAR(raw.lines[j].tilt_start, 0.1 + 0.1 * j, kAngleTol) << "line " << j;
    EXPECT_EQ(raw.lines[j].tilt_end, raw.lines[j].tilt_start);  // the head stood still
  }
  EXPECT_EQ(raw.lines.front().tilt_start, 0.1);  // the first line exactly at the start
  EXPECT_EQ(head.scans, 5);
}

TEST(SensorHeadTest, TiltSweepRunsDownwardsToo) {
  FakeSensorHead head;
  const lrf::RawTiltScan raw = tilt_scan(head, TiltSweep{0.6, 0.0, 4});
  ASSERT_EQ(raw.lines.size(), 4u);
  EXPECT_NEAR(raw.lines[1].tilt_start, 0.4, kAngleTol);
  EXPECT_NEAR(raw.lines.back().tilt_start, 0.0, kAngleTol);
}

TEST(SensorHeadTest, TiltSweepKeepsPanAndRollAndRecordsLinesInTimeOrder) {
  FakeSensorHead head;
  head.set_angles({0.3, 0.9, -0.1});
  const lrf::RawTiltScan raw = tilt_scan(head, TiltSweep{0.0, 0.2, 3});
  ASSERT_EQ(head.moves.size(), 3u);
  for (const geometry::MotorAngles& m : head.moves) {
    EXPECT_EQ(m.alpha, 0.3);
    EXPECT_EQ(m.gamma, -0.1);
  }
  for (std::size_t j = 0; j < raw.lines.size(); ++j) {
    EXPECT_EQ(raw.lines[j].pan, 0.3);
    EXPECT_EQ(raw.lines[j].roll, -0.1);
    // Scan j is the j-th the head took, one scan period after the one before.
    EXPECT_EQ(raw.lines[j].ranges_mm.front(), static_cast<std::uint16_t>(1000 + j));
    EXPECT_DOUBLE_EQ(raw.lines[j].time_s, 0.1 * static_cast<double>(j));
  }
}

TEST(SensorHeadTest, TiltScanTakesItsStepRangeFromTheHeadsUrg) {
  FakeSensorHead head;
  const lrf::RawTiltScan raw = tilt_scan(head, TiltSweep{0.0, 0.1, 2});
  EXPECT_EQ(raw.first_step, 100);
  EXPECT_EQ(raw.last_step, 600);
  EXPECT_EQ(raw.lines[0].ranges_mm.size(), static_cast<std::size_t>(raw.steps()));
}

TEST(SensorHeadTest, AfterLineRunsRightAfterEachLineIsScanned) {
  FakeSensorHead head;
  std::vector<int> lines, scans_then;
  tilt_scan(head, TiltSweep{0.0, 0.3, 4}, [&](int line) {
    lines.push_back(line);
    scans_then.push_back(head.scans);
  });
  EXPECT_EQ(lines, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(scans_then, (std::vector<int>{1, 2, 3, 4}));  // after its scan, before the next
}

TEST(SensorHeadTest, InvalidSweepIsRefusedBeforeTheHeadMoves) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [sweep, why] :
       {std::pair{TiltSweep{0.0, 0.5, 1}, "at least 2 lines"},
        std::pair{TiltSweep{nan, 0.5, 10}, "finite"},
        std::pair{TiltSweep{0.0, std::numeric_limits<double>::infinity(), 10}, "finite"},
        std::pair{TiltSweep{0.2, 0.2, 10}, "must differ"}}) {
    FakeSensorHead head;
    EXPECT_NE(sweep.validate().find(why), std::string::npos) << sweep.validate();
    const std::string error = error_of([&] { tilt_scan(head, sweep); });
    EXPECT_NE(error.find(why), std::string::npos) << error;
    EXPECT_TRUE(head.moves.empty());
    EXPECT_EQ(head.scans, 0);
  }
  EXPECT_EQ(TiltSweep{}.validate(), "");
}

TEST(SensorHeadTest, SweepBeyondTheTiltLimitStopsAtTheFirstLineOutside) {
  FakeSensorHead head(-0.5, 0.35);
  // Lines at 0, 0.1, …, 0.5: line 4 (0.4) is the first beyond 0.35.
  const std::string error = error_of([&] { tilt_scan(head, TiltSweep{0.0, 0.5, 6}); });
  EXPECT_NE(error.find("limits at line 4"), std::string::npos) << error;
  EXPECT_EQ(head.scans, 4);
  EXPECT_EQ(head.moves.size(), 5u);
}

TEST(SensorHeadTest, DurationsConvertToSeconds) {
  EXPECT_DOUBLE_EQ(to_seconds(std::chrono::milliseconds(1500)), 1.5);
  EXPECT_DOUBLE_EQ(to_seconds(std::chrono::nanoseconds(250)), 250e-9);
  EXPECT_DOUBLE_EQ(to_seconds(Duration{0}), 0.0);
}

}  // namespace
}  // namespace osr::head
