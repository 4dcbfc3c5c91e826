#pragma once
// `osr ros`: a ROS 1 node that streams a head (head_stream.hpp) on osr's topics at the head's
// pace — a simulated head is held back to the wall clock — and takes commands: head angles on
// /osr/cmd/angles (geometry_msgs/Vector3: x = α, y = β, z = γ, rad) and pause/resume on
// /osr/cmd/run (std_msgs/Bool). Stops cleanly on SIGINT or SIGTERM.

#include <Eigen/Geometry>
#include <functional>
#include <string>

#include "osr/ros/stream_options.hpp"

namespace osr::ros {

struct NodeOptions {
  std::string name = "osr";
  double max_seconds = 0;         // wall seconds to run; 0: until SIGINT
  double master_timeout_s = 3.0;  // give up on an unreachable master after this long
  bool real_time = true;          // hold a simulated head back to the wall clock
  StreamOptions stream;           // its duration_s is ignored (max_seconds rules)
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
