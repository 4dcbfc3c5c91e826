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
#include <tf2_msgs/TFMessage.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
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
    master_.reset();
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  fs::path dir_;
  std::unique_ptr<LocalMaster> master_;
};

TEST_F(NodeTest, ScansCloudsImagesAndTfArriveAndSigintStopsTheNode) {
  master_ = std::make_unique<LocalMaster>(dir_.string());
  int argc = 0;
  ::ros::init(argc, nullptr, "osr_node_test",
              ::ros::init_options::AnonymousName | ::ros::init_options::NoSigintHandler);
  const auto master_end = Clock::now() + std::chrono::seconds(20);
  while (!::ros::master::check() && Clock::now() < master_end)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(::ros::master::check());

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
  const auto end = Clock::now() + std::chrono::seconds(60);
  while (Clock::now() < end && (scan_stamps.size() < 8 || clouds < 1 || images < 2 || infos < 2)) {
    ::ros::spinOnce();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(node, SIGINT);
  const int status = wait_process(node, 20);
  const std::string output = read_text(log);
  ::ros::shutdown();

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
