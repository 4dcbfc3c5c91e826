#include "osr/ros/ros_node.hpp"

#include <geometry_msgs/Vector3.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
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

// Publishes each message on its topic, holding back until the wall clock reaches the stamp
// (or `must_stop` says the node is to stop: a signal, its time is up).
class NodeWriter : public MessageWriter {
 public:
  NodeWriter(::ros::NodeHandle& node, bool real_time, std::function<bool()> must_stop)
      : node_(node), real_time_(real_time), must_stop_(std::move(must_stop)) {}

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

  // Work run on the node is ended between two messages when it must stop (NodeInterrupted).
  void set_interruptible(bool on) { interruptible_ = on; }

 private:
  template <typename M>
  void send(const std::string& topic, const M& m, const ::ros::Time& stamp) {
    if (real_time_ && !stamp.isZero()) {
      // In short sleeps, so that a signal is seen at once (a simulated safety wait or drive
      // may put the next message a minute ahead).
      for (double ahead = (stamp - ::ros::Time::now()).toSec(); ahead > 0 && !must_stop_();
           ahead = (stamp - ::ros::Time::now()).toSec())
        ::ros::WallDuration(std::min(ahead, 0.05)).sleep();
    }
    if (interruptible_ && must_stop_()) throw NodeInterrupted{};
    auto it = publishers_.find(topic);
    if (it == publishers_.end()) {
      const bool state = topic == Topics::kState;  // latched; state changes may come in bursts
      it = publishers_.emplace(topic, node_.advertise<M>(topic, state ? 100 : 10, state)).first;
    }
    it->second.publish(m);
    ::ros::spinOnce();  // commands arrive between messages
  }

  ::ros::NodeHandle& node_;
  bool real_time_;
  std::function<bool()> must_stop_;
  bool interruptible_ = false;
  std::map<std::string, ::ros::Publisher> publishers_;
};

// The node's side of NodeSession: the observed head, and the state and markers through the
// same observer as everything else.
class Session : public NodeSession {
 public:
  Session(head::SensorHead& head, MessageObserver& observer, std::function<bool()> keep_going)
      : observed_(head, observer), observer_(observer), keep_going_(std::move(keep_going)) {}
  head::SensorHead& head() override { return observed_; }
  bool keep_going() override { return keep_going_(); }
  void publish_state(const std::string& text, double time_s) override {
    observer_.on_state(text, time_s);
  }
  void publish_markers(const MarkerSet& markers, double time_s) override {
    observer_.on_markers(markers, time_s);
  }
  void publish_cloud(const PointGrid& grid, double time_s) override {
    observer_.on_cloud(grid, nullptr, time_s);
  }

 private:
  ObservedHead observed_;
  MessageObserver& observer_;
  std::function<bool()> keep_going_;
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

    const auto start = std::chrono::steady_clock::now();
    const auto must_stop = [&] {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return g_stop || !::ros::ok() || (options.max_seconds > 0 && wall >= options.max_seconds);
    };
    NodeWriter writer(node, options.real_time, must_stop);
    const ::ros::Time base = ::ros::Time::now() - ::ros::Duration(head::to_seconds(head.now()));
    MessageObserver observer(head, writer, base, {}, std::move(world_from_robot),
                             options.body_frames
                                 ? options.body_frames
                                 : MessageObserver::fixed_frames(options.stream.robot_frames));
    const auto keep_going = [&] {
      while (paused && !g_stop && ::ros::ok()) {
        ::ros::spinOnce();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      return !must_stop();
    };
    if (options.work) {
      Session session(head, observer, keep_going);
      writer.set_interruptible(true);
      try {
        options.work(session);
      } catch (const NodeInterrupted&) {
      }
      writer.set_interruptible(false);
      char stopped[80];
      std::snprintf(stopped, sizeof stopped, "{\"state\":\"stopped\",\"time_s\":%.3f}",
                    head::to_seconds(head.now()));
      observer.on_state(stopped, head::to_seconds(head.now()));
      report.counts = observer.counts();
    } else {
      StreamOptions stream = options.stream;
      stream.duration_s = 0;
      report.counts = stream_head(head, observer, stream, keep_going, [&] { return pose; });
    }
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
