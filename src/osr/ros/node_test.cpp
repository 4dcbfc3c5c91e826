// `osr ros` against a real master on loopback: a test-owned rosmaster on a free port, the node
// as its own process, and a subscriber here that checks that scans, clouds, images,
// camera_info and tf arrive with the expected frame ids and spacing; SIGINT stops the node
// cleanly; an unreachable master is one error line and exit 1, not a hang.

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <tf2_msgs/TFMessage.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace osr::ros {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int free_loopback_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t n = sizeof a;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n) != 0) {
    ::close(s);
    return -1;
  }
  ::close(s);
  return ntohs(a.sin_port);
}

// A child process with its stdout and stderr in `log`.
pid_t spawn(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Waits up to `timeout` for `pid`; its exit status, or −1 if it did not end (then killed).
int wait_for(pid_t pid, std::chrono::seconds timeout) {
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

bool have_rosmaster() { return std::system("command -v rosmaster >/dev/null 2>&1") == 0; }

class NodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_rosmaster()) GTEST_SKIP() << "rosmaster is not installed (python3-rosmaster)";
    dir_ = fs::temp_directory_path() / ("osr_node_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    port_ = free_loopback_port();
    ASSERT_GT(port_, 0);
    const std::string uri = "http://127.0.0.1:" + std::to_string(port_) + "/";
    ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    ::setenv("ROS_HOME", dir_.c_str(), 1);
  }
  void TearDown() override {
    if (master_ > 0) {
      ::kill(master_, SIGINT);
      wait_for(master_, std::chrono::seconds(10));
    }
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  void start_master() {
    master_ =
        spawn({"rosmaster", "--core", "-p", std::to_string(port_)}, (dir_ / "master.log").string());
    ASSERT_GT(master_, 0);
  }

  fs::path dir_;
  int port_ = -1;
  pid_t master_ = -1;
};

TEST_F(NodeTest, ScansCloudsImagesAndTfArriveAndSigintStopsTheNode) {
  start_master();
  int argc = 0;
  ::ros::init(argc, nullptr, "osr_node_test",
              ::ros::init_options::AnonymousName | ::ros::init_options::NoSigintHandler);
  const auto master_end = Clock::now() + std::chrono::seconds(20);
  while (!::ros::master::check() && Clock::now() < master_end)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(::ros::master::check()) << read_text(dir_ / "master.log");

  const fs::path log = dir_ / "node.log";
  const pid_t node = spawn({OSR_PROGRAM, "ros", "--lines", "6", "--json"}, log.string());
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
  const int status = wait_for(node, std::chrono::seconds(20));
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
  EXPECT_EQ(tf_children, (std::set<std::string>{"robot", "lrf", "camera_left", "camera_right"}));
  // The URG's 100 ms per scan: consecutive scans never closer on the head's clock.
  for (std::size_t k = 1; k < scan_stamps.size(); ++k)
    EXPECT_GE(scan_stamps[k] - scan_stamps[k - 1], 0.0999) << k;
}

TEST_F(NodeTest, AnUnreachableMasterIsOneErrorLineNotAHang) {
  // No master on the port.
  const fs::path log = dir_ / "node.log";
  const auto t0 = Clock::now();
  const pid_t node = spawn({OSR_PROGRAM, "ros", "--lines", "4"}, log.string());
  ASSERT_GT(node, 0);
  EXPECT_EQ(wait_for(node, std::chrono::seconds(30)), 1);
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(30));
  const std::string output = read_text(log);
  EXPECT_NE(output.find("cannot reach the ROS master at http://127.0.0.1:"), std::string::npos)
      << output;
}

}  // namespace
}  // namespace osr::ros
