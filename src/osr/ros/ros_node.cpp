#include "osr/ros/ros_node.hpp"

#include <geometry_msgs/Vector3.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <map>
#include <thread>

#include "osr/core/error.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/ros/head_stream.hpp"
#include "osr/ros/message_memory.hpp"

namespace osr::ros {
namespace {

std::atomic<bool> g_stop{false};  // set by the signal handler only
void request_stop(int) { g_stop = true; }

// Publishes each message on its topic, holding back until the wall clock reaches the stamp.
class NodeWriter : public MessageWriter {
 public:
  NodeWriter(::ros::NodeHandle& node, bool real_time) : node_(node), real_time_(real_time) {}

  void write(const std::string& t, const sensor_msgs::LaserScan& m) override {
    send(t, m, m.header.stamp);
  }
  void write(const std::string& t, const sensor_msgs::PointCloud2& m) override {
    send(t, m, m.header.stamp);
  }
  void write(const std::string& t, const sensor_msgs::Image& m) override {
    send(t, m, m.header.stamp);
  }
  void write(const std::string& t, const sensor_msgs::CameraInfo& m) override {
    send(t, m, m.header.stamp);
  }
  void write(const std::string& t, const tf2_msgs::TFMessage& m) override {
    send(t, m, m.transforms.empty() ? ::ros::Time() : m.transforms.front().header.stamp);
  }
  void write(const std::string& t, const visualization_msgs::MarkerArray& m) override {
    send(t, m, ::ros::Time());
  }
  void write(const std::string& t, const std_msgs::String& m, const ::ros::Time& stamp) override {
    send(t, m, stamp);
  }

 private:
  template <typename M>
  void send(const std::string& topic, const M& m, const ::ros::Time& stamp) {
    if (real_time_ && !stamp.isZero()) {
      const double ahead = (stamp - ::ros::Time::now()).toSec();
      if (ahead > 0 && ahead < 5.0) ::ros::WallDuration(ahead).sleep();
    }
    auto it = publishers_.find(topic);
    if (it == publishers_.end())
      it = publishers_.emplace(topic, node_.advertise<M>(topic, 10, topic == Topics::kState)).first;
    it->second.publish(m);
    ::ros::spinOnce();  // commands arrive between messages
  }

  ::ros::NodeHandle& node_;
  bool real_time_;
  std::map<std::string, ::ros::Publisher> publishers_;
};

}  // namespace

std::string NodeOptions::validate() const {
  if (name.empty()) return "the node needs a name";
  if (!(max_seconds >= 0)) return "max_seconds must be >= 0";
  if (!(master_timeout_s > 0)) return "master_timeout_s must be > 0";
  StreamOptions s = stream;
  s.duration_s = 0;
  if (std::string bad = s.validate(); !bad.empty()) return "stream: " + bad;
  return {};
}

NodeReport run_node(head::SensorHead& head, const NodeOptions& options,
                    std::function<Eigen::Isometry3d()> world_from_robot) {
  require_valid(options, "run_node");
  keep_message_memory();
  int argc = 0;
  ::ros::init(argc, nullptr, options.name, ::ros::init_options::NoSigintHandler);
  ::ros::master::setRetryTimeout(::ros::WallDuration(options.master_timeout_s));
  if (!::ros::master::check())
    throw Error("cannot reach the ROS master at " + ::ros::master::getURI() +
                " (is roscore running? ROS_MASTER_URI)");
  g_stop = false;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  NodeReport report;
  {
    ::ros::NodeHandle node;
    std::atomic<bool> paused{false};
    geometry::MotorAngles pose = geometry::kStandardHeadAngles;
    const ::ros::Subscriber angles = node.subscribe<geometry_msgs::Vector3>(
        Topics::kCmdAngles, 1, [&](const geometry_msgs::Vector3::ConstPtr& m) {
          pose = {m->x, m->y, m->z};
        });
    const ::ros::Subscriber run = node.subscribe<std_msgs::Bool>(
        Topics::kCmdRun, 1, [&](const std_msgs::Bool::ConstPtr& m) { paused = !m->data; });

    NodeWriter writer(node, options.real_time);
    const ::ros::Time base = ::ros::Time::now() - ::ros::Duration(head::to_seconds(head.now()));
    MessageObserver observer(head, writer, base, {}, std::move(world_from_robot),
                             MessageObserver::fixed_frames(options.stream.robot_frames));
    const auto start = std::chrono::steady_clock::now();
    const auto keep_going = [&] {
      while (paused && !g_stop && ::ros::ok()) {
        ::ros::spinOnce();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return !g_stop && ::ros::ok() && (options.max_seconds == 0 || wall < options.max_seconds);
    };
    StreamOptions stream = options.stream;
    stream.duration_s = 0;
    report.counts = stream_head(head, observer, stream, keep_going, [&] { return pose; });
    report.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.interrupted = g_stop;
  }
  ::ros::shutdown();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  return report;
}

}  // namespace osr::ros
