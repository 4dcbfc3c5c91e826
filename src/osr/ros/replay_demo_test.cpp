// `osr demo --replay` as a user runs it: a short bag recorded by `osr record` on a small head,
// replayed through the pipeline's sensing part, writes report.json with the pipeline's states
// and rear-monitor pictures; a file that is not a bag, a bag without a topic the replay needs
// and --config without --replay are one error line and exit 1.

#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "osr/ros/local_master.hpp"
#include "osr/ros/ros_test_util.hpp"

namespace osr::ros {
namespace {

namespace fs = std::filesystem;

using testing::read_text;

class ReplayDemoTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::make_test_dir(); }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs osr with `args`; its exit code, its output in `output`.
  int osr(std::vector<std::string> args, std::string* output = nullptr, double timeout_s = 120) {
    args.insert(args.begin(), OSR_PROGRAM);
    const fs::path log = dir_ / "osr.log";
    const pid_t pid = spawn_process(args, log.string());
    EXPECT_GT(pid, 0);
    const int code = wait_process(pid, timeout_s);
    if (output) *output = read_text(log);
    return code;
  }

  // The default head at 160×120 (a quarter of its focal length in pixels), as a config file.
  std::string small_config() {
    std::string yaml = read_text(fs::path(OSR_SOURCE_DIR) / "config" / "sensor_head.yaml");
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"image_width: 640", "image_width: 160"},
             {"image_height: 480", "image_height: 120"},
             {"540.0, 0.0, 319.5", "135.0, 0.0, 79.5"},
             {"0.0, 540.0, 239.5", "0.0, 135.0, 59.5"}})
      // Every occurrence (both cameras); plain text, not std::regex: GCC 12's regex trips
      // -Wmaybe-uninitialized under the sanitizers.
      for (std::size_t at = yaml.find(from); at != std::string::npos;
           at = yaml.find(from, at + to.size()))
        yaml.replace(at, from.size(), to);
    const std::string path = (dir_ / "small_head.yaml").string();
    std::ofstream(path) << yaml;
    return path;
  }

  int lines(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  }

  fs::path dir_;
};

TEST_F(ReplayDemoTest, ARecordedBagRunsTheSensingPipelineAndWritesItsReport) {
  const std::string config = small_config();
  const std::string bag = (dir_ / "street.bag").string();
  std::string out;
  ASSERT_EQ(
      osr({"record", "--config", config, "--out", bag, "--lines", "12", "--duration", "8"}, &out),
      0)
      << out;
  const std::string model = (dir_ / "cascade.osr").string();
  ASSERT_EQ(osr({"train", "--method", "cascade", "--scenes", "1", "--trees", "4", "--max-depth",
                 "6", "--cache", (dir_ / "scenes").string(), "--out", model},
                &out),
            0)
      << out;
  const fs::path demo = dir_ / "demo";
  ASSERT_EQ(
      osr({"demo", "--replay", bag, "--config", config, "--model", model, "--out", demo.string()},
          &out),
      0)
      << out;
  const nlohmann::json report = nlohmann::json::parse(read_text(demo / "report.json"));
  EXPECT_EQ(report["source"], "replay");
  EXPECT_NE(report["note"].get<std::string>().find("not executed"), std::string::npos);
  EXPECT_EQ(report["recording"]["sweep_lines"], 12);
  EXPECT_GE(report["recording"]["sweeps"].get<int>(), 2);
  ASSERT_FALSE(report["states"].empty());
  ASSERT_FALSE(report["events"].empty());
  EXPECT_EQ(report["events"][0]["from"], "search");
  // Whatever was found, nothing was driven or grasped: no event enters those states.
  for (const auto& e : report["events"]) {
    EXPECT_NE(e["to"], "approach");
    EXPECT_NE(e["to"], "grasp");
  }
  EXPECT_NE(report["ended"].get<std::string>().find("recording ended"), std::string::npos);
  EXPECT_GE(report["frames"].get<int>(), 1);
  int pictures = 0;
  for (const auto& entry : fs::directory_iterator(demo))
    pictures += entry.path().extension() == ".png";
  EXPECT_GE(pictures, 1);
}

TEST_F(ReplayDemoTest, NotABagAMissingTopicAndConfigWithoutReplayAreOneLineAndExit1) {
  const std::string junk = (dir_ / "junk.bag").string();
  std::ofstream(junk) << "this is not a bag\n";
  std::string out;
  EXPECT_EQ(osr({"demo", "--replay", junk, "--out", (dir_ / "d1").string()}, &out), 1);
  EXPECT_EQ(lines(out), 1) << out;
  EXPECT_NE(out.find("junk.bag"), std::string::npos) << out;

  const std::string scans_only = (dir_ / "scans.bag").string();
  {
    rosbag::Bag b(scans_only, rosbag::bagmode::Write);
    sensor_msgs::LaserScan s;
    s.header.stamp = ::ros::Time(100, 0);
    s.ranges.assign(682, 1.0f);
    s.angle_min = static_cast<float>((44 - 384) * 2 * M_PI / 1024);  // the URG-04LX step 44
    b.write("/osr/scan", s.header.stamp, s);
  }
  EXPECT_EQ(osr({"demo", "--replay", scans_only, "--out", (dir_ / "d2").string()}, &out), 1);
  EXPECT_EQ(lines(out), 1) << out;
  EXPECT_NE(out.find("/tf"), std::string::npos) << out;

  EXPECT_EQ(osr({"demo", "--config", small_config(), "--out", (dir_ / "d3").string()}, &out), 1);
  EXPECT_EQ(lines(out), 1) << out;
  EXPECT_FALSE(fs::exists(dir_ / "d3" / "report.json"));
}

}  // namespace
}  // namespace osr::ros
