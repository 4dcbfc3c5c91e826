// The command-line contract of DESIGN.md: exit codes, one-line errors, JSON keys.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace osr {
namespace {

using testing::run_osr;
const std::string kConfig = std::string(OSR_SOURCE_DIR) + "/config/sensor_head.yaml";

TEST(CliTest, HelpAndVersionExitZero) {
  EXPECT_EQ(run_osr("--help").exit_code, 0);
  const auto version = run_osr("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("osr 0."), std::string::npos);
  EXPECT_EQ(run_osr("project --help").exit_code, 0);
}

TEST(CliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(run_osr("").exit_code, 2);
  EXPECT_EQ(run_osr("no-such-command").exit_code, 2);
  EXPECT_EQ(run_osr("project --point 1,2").exit_code, 2);
  EXPECT_EQ(run_osr("project --point 1,0,0 --frame camera").exit_code, 2);
}

TEST(CliTest, ProjectPrintsCorrectPixelsAsJson) {
  const auto r = run_osr("project --config " + kConfig + " --frame lrf --point 1,0,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"robot", "lrf", "left_camera", "right_camera", "left_pixel", "right_pixel"})
    EXPECT_TRUE(j.contains(key)) << key;
  // Hand-computed in head_geometry_test: u = 319.5 ± 540·0.06, v = 239.5.
  EXPECT_NEAR(j["left_pixel"][0].get<double>(), 351.9, 1e-9);
  EXPECT_NEAR(j["left_pixel"][1].get<double>(), 239.5, 1e-9);
  EXPECT_NEAR(j["right_pixel"][0].get<double>(), 287.1, 1e-9);
  EXPECT_NEAR(j["robot"][2].get<double>(), 0.4, 1e-12);
}

TEST(CliTest, ProjectReportsWhyThereIsNoPixel) {
  const auto behind = run_osr("project --frame robot --point -1,0,0.4 --json");
  ASSERT_EQ(behind.exit_code, 0);
  const auto j = nlohmann::json::parse(behind.out);
  EXPECT_TRUE(j["left_pixel"].is_null());
  EXPECT_EQ(j["left_status"], "behind_camera");
  const auto text = run_osr("project --point 0.2,1,0");
  EXPECT_NE(text.out.find("none: outside the image"), std::string::npos) << text.out;
}

TEST(CliTest, TiltedHeadSeesTheFloorAtTheImageCentre) {
  // Tilt 30°: the floor point on the left camera's axis is 0.4/tan 30° = 0.6928 m ahead.
  const auto r = run_osr("project --angles 0,30,0 --frame robot --point 0.69282032,0.06,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["left_pixel"][0].get<double>(), 319.5, 1e-3);
  EXPECT_NEAR(j["left_pixel"][1].get<double>(), 239.5, 1e-3);
}

TEST(CliTest, BadConfigGivesOneLineNamingFileAndKey) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "osr_cli_test";
  std::filesystem::create_directories(dir);
  std::ifstream in(kConfig);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("focal_length: 0.004"), 19, "focal_length: -1");
  const auto bad = dir / "bad.yaml";
  std::ofstream(bad) << text;
  const auto r = run_osr("project --config " + bad.string() + " --point 1,0,0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "osr: " + bad.string() +
                       ": key 'cameras.left.focal_length': expected a number > 0, got -1\n");
  EXPECT_EQ(r.out, "");
}

TEST(CliTest, MissingConfigIsAUserError) {
  const auto r = run_osr("project --config /nonexistent/head.yaml --point 1,0,0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "osr: /nonexistent/head.yaml: no such YAML file\n");
}

// The demo runs the whole pipeline for about a minute (make demo); here only what it refuses
// before it starts: each a one-line user error, nothing written.
TEST(CliTest, DemoRefusesBadInputBeforeItStarts) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "osr_demo_test";
  std::filesystem::remove_all(dir);
  auto r = run_osr("demo --scene nonsense --out " + dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--scene"), std::string::npos) << r.err;
  r = run_osr("demo --max-seconds 0 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--max-seconds"), std::string::npos) << r.err;
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "report.json") << "{}"; }
  r = run_osr("demo --out " + dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("report.json"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "monitor_001_search.png"));
}

// Issue 18: a FIFO as --config waited forever, /dev/zero grew past 2 GB.
TEST(CliTest, SpecialFilesAsConfigAreRefusedAtOnce) {
  const std::string fifo = std::string(::testing::TempDir()) + "osr_cli_config.fifo";
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  auto r = run_osr("project --config " + fifo + " --point 1,0,0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "osr: " + fifo + ": is a FIFO (named pipe), expected a regular YAML file\n");
  r = run_osr("project --config /dev/zero --point 1,0,0");
  EXPECT_EQ(r.err, "osr: /dev/zero: is a device, expected a regular YAML file\n");
  EXPECT_EQ(r.exit_code, 1);
  std::filesystem::remove(fifo);
}

}  // namespace
}  // namespace osr
