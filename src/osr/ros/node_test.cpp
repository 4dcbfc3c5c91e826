// `osr ros` against a real master on loopback: a test-owned rosmaster on a free port, the node
// as its own process, and a subscriber here that checks that scans, clouds, images,
// camera_info and tf arrive with the expected frame ids and spacing; SIGINT stops the node
// cleanly; an unreachable master is one error line and exit 1, not a hang.

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <signal.h>
#include <std_msgs/String.h>
#include <sys/wait.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "osr/ros/local_master.hpp"
#include "osr/ros/ros_test_util.hpp"

namespace osr::ros {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

using testing::read_text;

class NodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!LocalMaster::available()) GTEST_SKIP() << "rosmaster is not installed (python3-rosmaster)";
    dir_ = testing::make_test_dir();
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  static void TearDownTestSuite() {
    if (::ros::isStarted()) ::ros::shutdown();
    master_.reset();
    if (!master_dir_.empty()) fs::remove_all(master_dir_);
  }

  // This process's ROS client on the suite's master: roscpp keeps the master of its first
  // init for the whole process, so the tests share one; the node processes they start find it
  // through ROS_MASTER_URI. True once the master answers.
  static bool connect() {
    if (!master_) {
      master_dir_ = testing::make_test_dir("_master");  // not the test's own dir_
      master_ = std::make_unique<LocalMaster>(master_dir_.string());
      int argc = 0;
      ::ros::init(argc, nullptr, "osr_node_test",
                  ::ros::init_options::AnonymousName | ::ros::init_options::NoSigintHandler);
    }
    ::setenv("ROS_MASTER_URI", master_->uri().c_str(), 1);
    const auto end = Clock::now() + std::chrono::seconds(20);
    while (!::ros::master::check() && Clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return ::ros::master::check();
  }

  // Spins this process's subscriptions until `done()`, the node's exit or 60 s, then stops the
  // node with SIGINT: its exit status and its output.
  template <typename Done>
  static std::pair<int, std::string> spin_then_interrupt(pid_t node, const fs::path& log,
                                                         Done done) {
    const auto running = [node] {  // without reaping it: wait_process wants its status
      siginfo_t info{};
      return ::waitid(P_PID, node, &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
    };
    const auto end = Clock::now() + std::chrono::seconds(60);
    while (Clock::now() < end && !done() && running()) {
      ::ros::spinOnce();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(node, SIGINT);
    const int status = wait_process(node, 20);
    return {status, read_text(log)};
  }

  fs::path dir_;
  inline static std::unique_ptr<LocalMaster> master_;
  inline static fs::path master_dir_;
};

TEST_F(NodeTest, ScansCloudsImagesAndTfArriveAndSigintStopsTheNode) {
  ASSERT_TRUE(connect());

  const fs::path log = dir_ / "node.log";
  const pid_t node = spawn_process({OSR_PROGRAM, "ros", "--lines", "6", "--json"}, log.string());
  ASSERT_GT(node, 0);

  ::ros::NodeHandle nh;
  std::vector<double> scan_stamps;
  std::set<std::string> scan_frames, cloud_frames, image_frames, info_frames, tf_children;
  int clouds = 0, images = 0, infos = 0;
  std::uint32_t cloud_height = 0;
  auto s1 = nh.subscribe<sensor_msgs::LaserScan>("/osr/scan", 50, [&](const auto& m) {
    scan_stamps.push_back(m->header.stamp.toSec());
    scan_frames.insert(m->header.frame_id);
  });
  auto s2 = nh.subscribe<sensor_msgs::PointCloud2>("/osr/cloud", 5, [&](const auto& m) {
    ++clouds;
    cloud_frames.insert(m->header.frame_id);
    cloud_height = m->height;
  });
  auto s3 = nh.subscribe<sensor_msgs::Image>("/osr/left/image_raw", 5, [&](const auto& m) {
    ++images;
    image_frames.insert(m->header.frame_id);
  });
  auto s4 = nh.subscribe<sensor_msgs::CameraInfo>("/osr/right/camera_info", 5, [&](const auto& m) {
    ++infos;
    info_frames.insert(m->header.frame_id);
  });
  auto s5 = nh.subscribe<tf2_msgs::TFMessage>("/tf", 50, [&](const auto& m) {
    for (const auto& t : m->transforms) tf_children.insert(t.child_frame_id);
  });
  const auto [status, output] = spin_then_interrupt(node, log, [&] {
    return scan_stamps.size() >= 8 && clouds >= 1 && images >= 2 && infos >= 2;
  });

  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("\"interrupted\": true"), std::string::npos) << output;
  ASSERT_GE(scan_stamps.size(), 8u) << output;
  EXPECT_GE(clouds, 1);
  EXPECT_GE(images, 2);
  EXPECT_GE(infos, 2);
  EXPECT_EQ(scan_frames, std::set<std::string>{"lrf"});
  EXPECT_EQ(cloud_frames, std::set<std::string>{"robot"});
  EXPECT_EQ(cloud_height, 6u);  // one row per sweep line
  EXPECT_EQ(image_frames, std::set<std::string>{"camera_left"});
  EXPECT_EQ(info_frames, std::set<std::string>{"camera_right"});
  EXPECT_EQ(tf_children,
            (std::set<std::string>{"robot", "lrf", "camera_left", "camera_right", "right_hand",
                                   "right_hand_eye", "left_hand", "left_hand_eye"}));
  // The URG's 100 ms per scan: consecutive scans never closer on the head's clock.
  for (std::size_t k = 1; k < scan_stamps.size(); ++k)
    EXPECT_GE(scan_stamps[k] - scan_stamps[k - 1], 0.0999) << k;
}

// `osr ros --pipeline` on the simulated street, not held back to the wall clock: /osr/state
// carries the pipeline's states as JSON lines, changes of state with the outcome that led to
// them, and /osr/markers its markers in Σr.
TEST_F(NodeTest, ThePipelinesStatesAndMarkersArrive) {
  const fs::path model = dir_ / "cascade.osr";
  const fs::path train_log = dir_ / "train.log";
  const pid_t train = spawn_process(
      {OSR_PROGRAM, "train", "--method", "cascade", "--scenes", "1", "--trees", "4", "--max-depth",
       "6", "--cache", (dir_ / "scenes").string(), "--out", model.string()},
      train_log.string());
  ASSERT_GT(train, 0);
  ASSERT_EQ(wait_process(train, 120), 0) << read_text(train_log);

  ASSERT_TRUE(connect());

  ::ros::NodeHandle nh;
  std::vector<nlohmann::json> states;
  std::set<std::string> marker_frames;
  int changes = 0, marker_arrays = 0;
  auto s1 = nh.subscribe<std_msgs::String>("/osr/state", 200, [&](const auto& m) {
    states.push_back(nlohmann::json::parse(m->data, nullptr, false));
    if (states.back().is_object() && states.back().contains("from")) ++changes;
  });
  auto s2 = nh.subscribe<visualization_msgs::MarkerArray>("/osr/markers", 20, [&](const auto& m) {
    ++marker_arrays;
    for (const auto& marker : m->markers) marker_frames.insert(marker.header.frame_id);
  });
  const fs::path log = dir_ / "node.log";
  const pid_t node = spawn_process({OSR_PROGRAM, "ros", "--pipeline", "--model", model.string(),
                                    "--no-wait", "--lines", "12", "--json"},
                                   log.string());
  ASSERT_GT(node, 0);
  const auto [status, output] =
      spin_then_interrupt(node, log, [&] { return changes >= 2 && marker_arrays >= 1; });

  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("\"pipeline\": {"), std::string::npos) << output;
  EXPECT_GE(changes, 2) << output;
  EXPECT_GE(marker_arrays, 1);
  EXPECT_EQ(marker_frames, std::set<std::string>{"robot"});
  const std::set<std::string> names = {"search", "confirm", "track", "scan", "measure", "approach",
                                       "grasp",  "check",   "sort",  "done", "stopped"};
  for (const nlohmann::json& j : states) {
    ASSERT_TRUE(j.is_object() && j.contains("state")) << j.dump();
    EXPECT_EQ(names.count(j["state"].get<std::string>()), 1u) << j.dump();
    EXPECT_TRUE(j["time_s"].is_number()) << j.dump();
    if (j.contains("from")) {
      EXPECT_TRUE(j.contains("outcome")) << j.dump();
      EXPECT_TRUE(j["kind"] != "transition" || j["from"] != j["state"]) << j.dump();
    }
  }
}

TEST_F(NodeTest, AnUnreachableMasterIsOneErrorLineNotAHang) {
  // ROS_MASTER_URI names a port where nothing listens.
  const std::string uri = "http://127.0.0.1:" + std::to_string(free_loopback_port()) + "/";
  ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
  const fs::path log = dir_ / "node.log";
  const auto t0 = Clock::now();
  const pid_t node = spawn_process({OSR_PROGRAM, "ros", "--lines", "4"}, log.string());
  ASSERT_GT(node, 0);
  EXPECT_EQ(wait_process(node, 30), 1);
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(30));
  const std::string output = read_text(log);
  EXPECT_NE(output.find("cannot reach the ROS master at http://127.0.0.1:"), std::string::npos)
      << output;
}

}  // namespace
}  // namespace osr::ros
