#pragma once
// `osr ros`: a ROS 1 node that streams a head (head_stream.hpp) on osr's topics at the head's
// pace — a simulated head is held back to the wall clock — and takes commands: head angles on
// /osr/cmd/angles (geometry_msgs/Vector3: x = α, y = β, z = γ, rad) and pause/resume on
// /osr/cmd/run (std_msgs/Bool). Stops cleanly on SIGINT or SIGTERM. Instead of the stream it can
// run other work on the head (the Fig. 3 pipeline: tools/osr/ros_pipeline.hpp), which sees the
// head only through a NodeSession: whatever it does on that head is published as it happens.

#include <Eigen/Geometry>
#include <functional>
#include <string>

#include "osr/ros/marker_set.hpp"
#include "osr/ros/stream_options.hpp"

namespace osr::ros {

// What work run on the node sees: the head, observed (its lines, frames and moves are
// published), and /osr/state and /osr/markers.
class NodeSession {
 public:
  virtual ~NodeSession() = default;
  virtual head::SensorHead& head() = 0;
  // Waits while paused (/osr/cmd/run false); false once the node should stop (a signal,
  // max_seconds); those also end the work between two messages (NodeInterrupted).
  virtual bool keep_going() = 0;
  virtual void publish_state(const std::string& text, double time_s) = 0;  // latched
  virtual void publish_markers(const MarkerSet& markers, double time_s) = 0;
  virtual void publish_cloud(const PointGrid& grid, double time_s) = 0;  // Σr, /osr/cloud
};
// Thrown out of the work's head calls when the node must stop; run_node catches it.
struct NodeInterrupted {};
using NodeWork = std::function<void(NodeSession&)>;
// The robot's own frames for every tf message, asked each time (arms that move).
using BodyFramesSource = std::function<std::vector<geometry::NamedFrame>()>;

struct NodeOptions {
  std::string name = "osr";
  double max_seconds = 0;         // wall seconds to run; 0: until SIGINT
  double master_timeout_s = 3.0;  // give up on an unreachable master after this long
  bool real_time = true;          // hold a simulated head back to the wall clock
  StreamOptions stream;           // its duration_s is ignored (max_seconds rules)
  // Set: the node runs this on the head instead of streaming it (stream's sweep and
  // measurement unused), /osr/cmd/angles is ignored, and it stops when the work returns,
  // publishing {"state":"stopped","time_s":…} last.
  NodeWork work;
  BodyFramesSource body_frames;  // set: asked at every tf message instead of stream.robot_frames
  std::string validate() const;
};

struct NodeReport {
  StreamCounts counts;
  double wall_seconds = 0;
  bool interrupted = false;  // stopped by a signal
};

// Runs the node on `head`. Throws osr::Error("cannot reach the ROS master at …") when the
// master (ROS_MASTER_URI) does not answer within master_timeout_s.
NodeReport run_node(head::SensorHead& head, const NodeOptions& options,
                    std::function<Eigen::Isometry3d()> world_from_robot = {});

}  // namespace osr::ros
