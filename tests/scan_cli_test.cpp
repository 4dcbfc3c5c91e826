// `osr scan`, `osr eval scan`, `osr bench scan --help`: exit codes and JSON shapes.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace osr {
namespace {

using testing::run_osr;

const std::string kTable =
    std::string(OSR_SHARED_DIR) + "/data/pointclouds/table_scene_mug_stereo_textured.pcd";

// Runs osr with stderr in a file of this test's own (ctest runs tests in parallel and
// run_osr's stderr file is shared); returns the exit code and stderr.
testing::RunResult run_osr_own_stderr(const std::string& args, const std::string& tag) {
  const std::string err_file = std::string(::testing::TempDir()) + "osr_scan_cli_" + tag + ".txt";
  testing::RunResult r;
  const int status =
      std::system((std::string(OSR_PROGRAM) + " " + args + " >/dev/null 2>" + err_file).c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(err_file);
  return r;
}

TEST(ScanCliTest, RealCloudGivesPlanesAndObjectsAsJsonAndAPly) {
  if (!std::filesystem::exists(kTable)) GTEST_SKIP() << "shared data missing: " << kTable;
  const std::string ply = std::string(::testing::TempDir()) + "osr_scan_test.ply";
  const auto r = run_osr("scan --input " + kTable +
                         " --viewpoint 0,0,0 --floor-normal 0,-1,-0.6 --json --ply " + ply);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["planes"].size(), 1u);
  EXPECT_EQ(j["planes"][0]["normal"].size(), 3u);
  EXPECT_TRUE(j["planes"][0]["offset"].is_number());
  EXPECT_GT(j["planes"][0]["inliers"].get<int>(), 50000);
  EXPECT_TRUE(j["planes"][0]["floor"].get<bool>());
  ASSERT_GE(j["objects"].size(), 1u);  // the mug on the table
  for (const char* key : {"center", "axis", "length", "radius", "pose", "yaw", "points"}) {
    EXPECT_TRUE(j["objects"][0].contains(key)) << key;
  }
  EXPECT_TRUE(j["ms"].is_number());
  std::ifstream in(ply, std::ios::binary);
  std::string head(3, '\0');
  in.read(head.data(), 3);
  EXPECT_EQ(head, "ply");
  std::filesystem::remove(ply);
}

TEST(ScanCliTest, BadInputIsAUserErrorAndBadOptionsAUsageError) {
  const auto missing = run_osr_own_stderr("scan --input /nonexistent/x.pcd", "missing");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("/nonexistent/x.pcd"), std::string::npos);
  const std::string bad = std::string(::testing::TempDir()) + "osr_bad.pcd";
  {
    std::ofstream out(bad);
    out << "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 4\nDATA ascii\n1 2 3\n";
  }
  const auto wrong =
      run_osr_own_stderr("scan --input " + std::string(OSR_SOURCE_DIR) + "/README.md", "ext");
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("expected a .pcd or .ply file"), std::string::npos);
  const auto truncated = run_osr_own_stderr("scan --input " + bad, "truncated");
  EXPECT_EQ(truncated.exit_code, 1);
  EXPECT_NE(truncated.err.find("truncated"), std::string::npos);
  std::filesystem::remove(bad);
  EXPECT_EQ(run_osr("scan --input x.pcd --method ransac").exit_code, 2);
  EXPECT_EQ(run_osr("scan").exit_code, 2);
  EXPECT_EQ(run_osr("eval scan --scenes 0").exit_code, 2);
}

// The simulator's capture (issue 3): the same grid from scan.pcd and from scan_raw.txt via
// the tilt assembly, its floor, and the can at its true place.
TEST(ScanCliTest, SimulatedCaptureFromPcdAndFromRawScanAgree) {
  const std::string dir = std::string(::testing::TempDir()) + "osr_scan_sim";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(run_osr("sim scene --scene plane-cylinder --seed 3 --out " + dir).exit_code, 0);
  const auto truth = nlohmann::json::parse(std::ifstream(dir + "/truth.json"));
  ASSERT_EQ(truth["objects"].size(), 1u);
  const auto& can = truth["objects"][0];
  // The same points without their grid (issue 15): osr scan's own PLY holds the valid points.
  ASSERT_EQ(run_osr("scan --input " + dir + "/scan.pcd --ply " + dir + "/points.ply").exit_code, 0);
  for (const char* input : {"/scan.pcd", "/scan_raw.txt", "/points.ply"}) {
    const auto r = run_osr("scan --json --input " + dir + input);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_GE(j["planes"].size(), 1u) << input;
    EXPECT_GT(j["valid_points"].get<int>(), 10000) << input;  // of the 682-step lines
    EXPECT_TRUE(j["planes"][0]["floor"].get<bool>()) << input;
    EXPECT_GT(j["planes"][0]["normal"][2].get<double>(), std::cos(0.5 * M_PI / 180)) << input;
    ASSERT_EQ(j["objects"].size(), 1u) << input;
    const auto& o = j["objects"][0];
    double e2 = 0;
    for (int k = 0; k < 3; ++k) {
      e2 += std::pow(o["center"][k].get<double>() - can["center"][k].get<double>(), 2);
    }
    EXPECT_LT(std::sqrt(e2), 0.015) << input;  // a can 1.7 m away, ~50 points
    EXPECT_EQ(o["pose"], can["pose"]) << input;
    EXPECT_EQ(j["normals"], std::string(input) == "/points.ply" ? "unorganised_knn" : "organised");
    EXPECT_EQ(j["viewpoint"]["source"], "default");
  }
  std::filesystem::remove_all(dir);
}

TEST(ScanCliTest, EvalScanReportsTheIssuesFigures) {
  const auto r = run_osr("eval scan --scenes 3 --method rht --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"floor_precision", "floor_recall", "plane_angle_error_deg", "center_error_mm_median",
        "axis_error_deg_median", "yaw_error_deg_median", "detection_rate"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_GT(j["floor_precision"].get<double>(), 0.95);
  EXPECT_GT(j["detection_rate"].get<double>(), 0.5);
  EXPECT_EQ(run_osr("bench scan --help").exit_code, 0);
}

// Issue 18: a broken file is an error naming it (exit 1), never an empty street (exit 0), and
// a FIFO or a device is refused at once (a hang would fail on the test's ctest TIMEOUT).
TEST(ScanCliTest, GarbageCloudsAndSpecialFilesAreRefused) {
  const std::string dir = std::string(::testing::TempDir()) + "osr_scan_garbage";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto expect_refused = [&](const std::string& args, const std::string& message,
                                  const std::string& tag) {
    const auto r = run_osr_own_stderr("scan " + args, tag);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(r.err.find("osr: "), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  };
  const std::string header = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 20\nHEIGHT 20\n";
  std::ofstream(dir + "/nan.pcd") << header << "DATA ascii\n"
                                  << [] {
                                       std::string s;
                                       for (int i = 0; i < 400; ++i) s += "nan inf -inf\n";
                                       return s;
                                     }();
  expect_refused("--input " + dir + "/nan.pcd", "only 0 of 400 points are valid", "nan");
  std::string body(12 * 400, '\0');
  unsigned state = 18;
  for (char& c : body) c = static_cast<char>((state = state * 1103515245u + 12345u) >> 24);
  std::ofstream(dir + "/random.pcd", std::ios::binary) << header << "DATA binary\n" << body;
  expect_refused("--input " + dir + "/random.pcd", "key 'DATA': point ", "random");
  std::ofstream(dir + "/tilt.txt") << "# osr scan_raw 1\n# steps 44 46\n0 0 1e300 0 0 1 2 3\n";
  expect_refused("--input " + dir + "/tilt.txt", "line 3: tilt_start_rad 1e300 is out of range",
                 "tilt");
  // PLY (issue 15): NaN only, truncated, no x y z; an unorganised PCD without x y z.
  std::string nan_ply =
      "ply\nformat ascii 1.0\nelement vertex 400\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  for (int i = 0; i < 400; ++i) nan_ply += "nan nan nan\n";
  std::ofstream(dir + "/nan.ply") << nan_ply;
  expect_refused("--input " + dir + "/nan.ply", "only 0 of 400 points are valid", "nan_ply");
  std::ofstream(dir + "/short.ply", std::ios::binary)
      << "ply\nformat binary_little_endian 1.0\nelement vertex 400\nproperty float x\n"
         "property float y\nproperty float z\nend_header\n"
      << std::string(12 * 399, '\0');
  expect_refused("--input " + dir + "/short.ply", "truncated binary data", "short_ply");
  std::ofstream(dir + "/noxyz.ply") << "ply\nformat ascii 1.0\nelement vertex 1\n"
                                       "property float u\nproperty float v\nend_header\n1 2\n";
  expect_refused("--input " + dir + "/noxyz.ply", "the vertices need x, y and z", "noxyz_ply");
  std::ofstream(dir + "/noxyz.pcd") << "FIELDS u v\nSIZE 4 4\nTYPE F F\nWIDTH 1\nHEIGHT 1\n"
                                       "POINTS 1\nDATA ascii\n1 2\n";
  expect_refused("--input " + dir + "/noxyz.pcd", "needs x, y and z", "noxyz_pcd");
  // Points enough, but all on one line: no normal, so no plane finder can run.
  std::string line_ply =
      "ply\nformat ascii 1.0\nelement vertex 1000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  for (int i = 0; i < 1000; ++i) line_ply += std::to_string(1 + 0.002 * i) + " 0.1 0\n";
  std::ofstream(dir + "/line.ply") << line_ply;
  expect_refused("--input " + dir + "/line.ply", "no point has a normal (unorganised_knn)", "line");
  ASSERT_EQ(mkfifo((dir + "/fifo.pcd").c_str(), 0600), 0);
  expect_refused("--input " + dir + "/fifo.pcd", "is a FIFO (named pipe)", "fifo");
  expect_refused("--input " + dir + "/tilt.txt --config /dev/zero", "/dev/zero: is a device",
                 "zero");
  expect_refused("--input " + dir + "/tilt.txt --config " + dir + "/fifo.pcd",
                 "is a FIFO (named pipe), expected a regular YAML file", "fifo_config");
  std::filesystem::remove_all(dir);
}

TEST(ScanCliTest, OutputsAreNotReplacedWithoutForce) {
  if (!std::filesystem::exists(kTable)) GTEST_SKIP() << "shared data missing: " << kTable;
  const std::string ply = std::string(::testing::TempDir()) + "osr_scan_force.ply";
  std::ofstream(ply) << "old";
  const std::string scan = "scan --input " + kTable + " --ply " + ply;
  const auto r = run_osr_own_stderr(scan, "force");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "osr: " + ply + ": key '--ply': already exists; pass --force to replace it\n");
  EXPECT_EQ(std::filesystem::file_size(ply), 3u);
  // A --png into a missing folder fails before the PLY is written.
  std::filesystem::remove(ply);
  const auto png = run_osr_own_stderr(scan + " --png /nonexistent/v.png", "png");
  EXPECT_EQ(png.exit_code, 1);
  EXPECT_NE(png.err.find("key '--png': folder /nonexistent does not exist"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(ply));
}

}  // namespace
}  // namespace osr
