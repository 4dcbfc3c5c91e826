#include "osr/io/scan_raw.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "osr/io/config_error.hpp"
#include "osr/lrf/tilt_assembly.hpp"

namespace osr::io {
namespace {

std::string scan_raw_error_of(const std::string& text) {
  try {
    parse_scan_raw(text, "scan_raw.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kHeader =
    "# osr scan_raw 1\n# steps 10 12\n"
    "# fields: time_s pan_rad tilt_start_rad tilt_end_rad roll_rad ranges_mm...\n";

TEST(ScanRawTest, ParsesAHandWrittenFile) {
  const std::string text = std::string(kHeader) +
                           "0.1 0.5 -0.25 -0.2 0 1000 7 5600\n"
                           "# a comment\n"
                           "\n"
                           "0.2 0.5 -0.2 -0.15 0.01 19 20 65535\n";
  const lrf::RawTiltScan scan = parse_scan_raw(text, "x");
  EXPECT_EQ(scan.first_step, 10);
  EXPECT_EQ(scan.last_step, 12);
  ASSERT_EQ(scan.lines.size(), 2u);
  EXPECT_DOUBLE_EQ(scan.lines[0].time_s, 0.1);
  EXPECT_DOUBLE_EQ(scan.lines[0].pan, 0.5);
  EXPECT_DOUBLE_EQ(scan.lines[0].tilt_start, -0.25);
  EXPECT_DOUBLE_EQ(scan.lines[0].tilt_end, -0.2);
  EXPECT_DOUBLE_EQ(scan.lines[1].roll, 0.01);
  EXPECT_EQ(scan.lines[0].ranges_mm, (std::vector<std::uint16_t>{1000, 7, 5600}));
  EXPECT_EQ(scan.lines[1].ranges_mm, (std::vector<std::uint16_t>{19, 20, 65535}));
}

TEST(ScanRawTest, WriterGivesTheDocumentedText) {
  lrf::RawTiltScan scan;
  scan.first_step = 44;
  scan.last_step = 45;
  scan.lines.push_back({0.1, 0.0, -0.5, -0.25, 0.0, {1234, 0}});
  EXPECT_EQ(format_scan_raw(scan),
            "# osr scan_raw 1\n# steps 44 45\n"
            "# fields: time_s pan_rad tilt_start_rad tilt_end_rad roll_rad ranges_mm...\n"
            "0.1 0 -0.5 -0.25 0 1234 0\n");
}

TEST(ScanRawTest, RoundTripsThroughAFile) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  std::uniform_int_distribution<int> range(0, 5600);
  lrf::RawTiltScan scan;  // 44..725
  for (int j = 0; j < 20; ++j) {
    lrf::RawScanLine line{0.1 * j, angle(rng), angle(rng), angle(rng), angle(rng), {}};
    for (int s = 0; s < scan.steps(); ++s) line.ranges_mm.push_back(range(rng));
    scan.lines.push_back(line);
  }
  const auto path = std::filesystem::temp_directory_path() / "osr_scan_raw_test.txt";
  write_scan_raw(path.string(), scan);
  const lrf::RawTiltScan back = read_scan_raw(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(back.lines.size(), scan.lines.size());
  EXPECT_EQ(back.first_step, 44);
  EXPECT_EQ(back.last_step, 725);
  for (std::size_t j = 0; j < scan.lines.size(); ++j) {
    EXPECT_NEAR(back.lines[j].pan, scan.lines[j].pan, 1e-8);
    EXPECT_NEAR(back.lines[j].tilt_start, scan.lines[j].tilt_start, 1e-8);
    EXPECT_NEAR(back.lines[j].tilt_end, scan.lines[j].tilt_end, 1e-8);
    EXPECT_NEAR(back.lines[j].roll, scan.lines[j].roll, 1e-8);
    EXPECT_NEAR(back.lines[j].time_s, scan.lines[j].time_s, 1e-8);
    EXPECT_EQ(back.lines[j].ranges_mm, scan.lines[j].ranges_mm);
  }
}

TEST(ScanRawTest, MalformedFilesNameFileAndLine) {
  EXPECT_EQ(scan_raw_error_of(""), "scan_raw.txt: empty file (expected '# osr scan_raw 1')");
  EXPECT_EQ(scan_raw_error_of("# osr scan_raw 2\n"),
            "scan_raw.txt: line 1: expected '# osr scan_raw 1'");
  EXPECT_EQ(scan_raw_error_of("# osr scan_raw 1\n"),
            "scan_raw.txt: line 2: missing '# steps FIRST LAST'");
  EXPECT_EQ(scan_raw_error_of("# osr scan_raw 1\n# steps 44\n"),
            "scan_raw.txt: line 2: expected '# steps FIRST LAST'");
  EXPECT_EQ(scan_raw_error_of("# osr scan_raw 1\n# steps 50 44\n"),
            "scan_raw.txt: line 2: need 0 <= FIRST <= LAST (got 50 44)");
  EXPECT_EQ(scan_raw_error_of(std::string(kHeader) + "0 0 0 0 0 1 2\n"),
            "scan_raw.txt: line 4: expected 8 values (5 numbers + 3 ranges), got 7");
  EXPECT_EQ(scan_raw_error_of(std::string(kHeader) + "0 0 0 0 0 1 2 3\n0 0 x 0 0 1 2 3\n"),
            "scan_raw.txt: line 5: tilt_start_rad is not a finite number: 'x'");
  EXPECT_EQ(scan_raw_error_of(std::string(kHeader) + "0 0 0 0 nan 1 2 3\n"),
            "scan_raw.txt: line 4: roll_rad is not a finite number: 'nan'");
  EXPECT_EQ(scan_raw_error_of(std::string(kHeader) + "0 0 0 0 0 1 2.5 3\n"),
            "scan_raw.txt: line 4: range 1 is not an integer in 0..65535: '2.5'");
  EXPECT_EQ(scan_raw_error_of(std::string(kHeader) + "0 0 0 0 0 1 2 70000\n"),
            "scan_raw.txt: line 4: range 2 is not an integer in 0..65535: '70000'");
  EXPECT_EQ(scan_raw_error_of(std::string(kHeader) + "0 0 0 0 0 -1 2 3\n"),
            "scan_raw.txt: line 4: range 0 is not an integer in 0..65535: '-1'");
}

TEST(ScanRawTest, MissingFileAndBadWriteAreInputErrors) {
  EXPECT_THROW(read_scan_raw("/nonexistent/dir/scan_raw.txt"), InputError);
  lrf::RawTiltScan scan;
  scan.lines.push_back({});  // no ranges: inconsistent
  try {
    write_scan_raw("/nonexistent/dir/x.txt", scan);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/x.txt: scan 0 holds 0 ranges, expected 682");
  }
}

TEST(ScanRawTest, AFloorSweepThroughTheFileAssemblesFlat) {
  // A tilt sweep over the floor z = 0 (pivot 0.4 m up), written, read back and assembled: the
  // points lie on the floor to the file's millimetre rounding.
  const geometry::HeadKinematics head;
  const UrgParameters urg;
  lrf::RawTiltScan scan;
  for (int j = 0; j < 8; ++j) {
    lrf::RawScanLine line{0.1 * j, 0.0, 0.4 + 0.02 * j, 0.42 + 0.02 * j, 0.0, {}};
    for (int s = scan.first_step; s <= scan.last_step; ++s) {
      const geometry::Transform h = head.robot_from_lrf({0.0, scan.tilt_at(line, s), 0.0});
      const Eigen::Vector3d d = h.linear() * urg.point(s, 1.0);
      const double t = d.z() < -1e-6 ? -h.translation().z() / d.z() : 1e9;
      line.ranges_mm.push_back(t < 5.0 ? static_cast<std::uint16_t>(std::lround(t * 1000)) : 0);
    }
    scan.lines.push_back(line);
  }
  const auto path = std::filesystem::temp_directory_path() / "osr_scan_raw_floor.txt";
  write_scan_raw(path.string(), scan);
  const PointGrid grid = lrf::assemble_tilt_scan(read_scan_raw(path.string()), head, urg);
  std::filesystem::remove(path);
  ASSERT_EQ(grid.width, 682);
  ASSERT_EQ(grid.height, 8);
  EXPECT_GT(grid.count_valid(), 1000u);
  for (const Eigen::Vector3f& p : grid.points)
    if (p.allFinite()) {
      EXPECT_NEAR(p.z(), 0.0, 1e-3);
    }
}

// Issue 18: angles of 1e300 rad gave planes and objects; a header alone gave an empty scan.
TEST(ScanRawTest, OutOfRangeAnglesAndTimesAndEmptyScansAreRefused) {
  const std::string h = kHeader;
  EXPECT_EQ(scan_raw_error_of(h + "0 0 1e300 0 0 1 2 3\n"),
            "scan_raw.txt: line 4: tilt_start_rad 1e300 is out of range (expected |angle| ≤ 2π)");
  EXPECT_EQ(scan_raw_error_of(h + "0 -7 0 0 0 1 2 3\n"),
            "scan_raw.txt: line 4: pan_rad -7 is out of range (expected |angle| ≤ 2π)");
  EXPECT_EQ(scan_raw_error_of(h + "0 0 0 6.5 0 1 2 3\n"),
            "scan_raw.txt: line 4: tilt_end_rad 6.5 is out of range (expected |angle| ≤ 2π)");
  EXPECT_EQ(scan_raw_error_of(h + "1e20 0 0 0 0 1 2 3\n"),
            "scan_raw.txt: line 4: time_s 1e20 is out of range (expected |t| ≤ 1e10 s)");
  EXPECT_EQ(scan_raw_error_of(h + "0 0 1e999 0 0 1 2 3\n"),
            "scan_raw.txt: line 4: tilt_start_rad is not a finite number: '1e999'");
  EXPECT_EQ(scan_raw_error_of(h), "scan_raw.txt: no scan lines after the header");
  EXPECT_EQ(scan_raw_error_of(h + "0 0 0 0 0 99999999999999999999 2 3\n"),
            "scan_raw.txt: line 4: range 0 is not an integer in 0..65535: "
            "'99999999999999999999'");
  EXPECT_EQ(scan_raw_error_of("# osr scan_raw 1\n# steps 0 99999999999999999999\n"),
            "scan_raw.txt: line 2: expected '# steps FIRST LAST'");
}

}  // namespace
}  // namespace osr::io
