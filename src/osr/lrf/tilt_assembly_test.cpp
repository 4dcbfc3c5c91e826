#include "osr/lrf/tilt_assembly.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "osr/core/units.hpp"

namespace osr::lrf {
namespace {

// Ranges are whole millimetres: a point may sit up to 0.5 mm off along its ray.
constexpr double kRoundingTolerance = 0.6e-3;

// Range (mm) from the LRF at `angles` on step `step` to the floor z = 0 of Σr, or 0 (the
// URG's "no return" code) when the beam misses it within DMAX.
std::uint16_t floor_range_mm(const geometry::HeadKinematics& head, const UrgParameters& urg,
                             const geometry::MotorAngles& angles, int step) {
  const geometry::Transform h = head.robot_from_lrf(angles);
  const Eigen::Vector3d d = h.linear() * urg.point(step, 1.0);
  const Eigen::Vector3d o = h.translation();
  if (d.z() >= -1e-9) return 0;
  const double t = -o.z() / d.z();
  if (t * 1000.0 > urg.max_range_mm) return 0;
  return static_cast<std::uint16_t>(std::lround(t * 1000.0));
}

TEST(TiltAssemblyTest, FloorScannedWhileTiltingComesBackFlat) {
  geometry::HeadKinematics head;
  head.pivot_in_robot = {0.1, -0.05, 0.45};
  const UrgParameters urg;
  RawTiltScan raw;
  // The head tilts continuously: each scan's β runs from tilt_start to tilt_end over its steps.
  for (int j = 0; j < 12; ++j) {
    RawScanLine line;
    line.time_s = 0.1 * j;
    line.pan = 10 * kDeg;
    line.roll = 2 * kDeg;
    line.tilt_start = (20 + 2 * j) * kDeg;
    line.tilt_end = (22 + 2 * j) * kDeg;
    for (int s = raw.first_step; s <= raw.last_step; ++s)
      line.ranges_mm.push_back(
          floor_range_mm(head, urg, {line.pan, raw.tilt_at(line, s), line.roll}, s));
    raw.lines.push_back(line);
  }
  raw.lines[3].ranges_mm[100] = 7;  // an error code: a hole, not a point
  const PointGrid grid = assemble_tilt_scan(raw, head, urg);
  ASSERT_EQ(grid.width, 682);
  ASSERT_EQ(grid.height, 12);
  ASSERT_TRUE(grid.consistent());
  EXPECT_FALSE(grid.has_labels());
  std::size_t points = 0;
  for (int j = 0; j < grid.height; ++j)
    for (int i = 0; i < grid.width; ++i) {
      const bool returned = raw.lines[j].ranges_mm[i] >= 20;
      ASSERT_EQ(grid.valid(i, j), returned) << i << "," << j;
      if (!returned) continue;
      ++points;
      EXPECT_NEAR(grid.at(i, j).z(), 0.0, kRoundingTolerance) << i << "," << j;
    }
  EXPECT_GT(points, 3000u);
  EXPECT_FALSE(grid.valid(100, 3));
  // The front beam (AFRT) of scan 0 lands straight ahead of the pivot along the pan direction.
  const Eigen::Vector3f front = grid.at(urg.front_step - urg.first_step, 0);
  const double bearing =
      std::atan2(front.y() - head.pivot_in_robot.y(), front.x() - head.pivot_in_robot.x());
  EXPECT_NEAR(bearing, 10 * kDeg, 0.5 * kDeg);
}

TEST(TiltAssemblyTest, TakingOneTiltPerScanWouldMissTheFloor) {
  // The same continuous sweep assembled as if β were tilt_start for the whole scan must give
  // points off the floor: the per-step interpolation matters (and the test above can fail).
  geometry::HeadKinematics head;
  const UrgParameters urg;
  RawTiltScan raw;
  RawScanLine line;
  line.tilt_start = 25 * kDeg;
  line.tilt_end = 35 * kDeg;
  for (int s = raw.first_step; s <= raw.last_step; ++s)
    line.ranges_mm.push_back(floor_range_mm(head, urg, {0, raw.tilt_at(line, s), 0}, s));
  raw.lines.push_back(line);
  RawTiltScan still = raw;
  still.lines[0].tilt_end = still.lines[0].tilt_start;
  const PointGrid wrong = assemble_tilt_scan(still, head, urg);
  const int i = 450;  // step 494, 39° left: β there is 6.6° past tilt_start
  ASSERT_TRUE(wrong.valid(i, 0));
  EXPECT_GT(std::abs(wrong.at(i, 0).z()), 0.02);
}

TEST(TiltAssemblyTest, DecodedScansAndPosesGiveTheSameGrid) {
  geometry::HeadKinematics head;
  const UrgParameters urg;
  RawTiltScan raw;
  std::vector<Scan> scans;
  std::vector<ScanPose> poses;
  for (int j = 0; j < 5; ++j) {
    RawScanLine line;
    line.tilt_start = line.tilt_end = (30 + 5 * j) * kDeg;
    for (int s = raw.first_step; s <= raw.last_step; ++s)
      line.ranges_mm.push_back(floor_range_mm(head, urg, {0, line.tilt_start, 0}, s));
    line.ranges_mm[5] = 6000;  // above DMAX: a hole
    raw.lines.push_back(line);
    Scan scan;
    scan.ranges_mm = line.ranges_mm;
    scans.push_back(scan);
    poses.push_back(ScanPose::fixed(0, line.tilt_start, 0));
  }
  const PointGrid a = assemble_tilt_scan(raw, head, urg);
  TiltAssembler assembler(head, urg);
  for (std::size_t j = 0; j < scans.size(); ++j) assembler.add(scans[j], poses[j]);
  const PointGrid b = assembler.grid();
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  EXPECT_FALSE(b.valid(5, 0));
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a.points[k].allFinite(), b.points[k].allFinite()) << k;
    if (a.points[k].allFinite()) {
      EXPECT_LT((a.points[k] - b.points[k]).norm(), 1e-6f);
    }
  }
  EXPECT_GT(b.count_valid(), 1000u);
}

}  // namespace
}  // namespace osr::lrf
