#pragma once
// Turns what the head produces into osr's ROS messages (ros_messages.hpp) and hands them to a
// MessageWriter: each scan line as LaserScan, each stereo frame as two Images with their
// CameraInfo, the tf tree whenever the motors stood still or a line or frame was taken, and
// the assembled clouds with their measured bottles. Stamps are `base` + the head's time.

#include <functional>

#include "osr/ros/message_writer.hpp"
#include "osr/ros/observed_head.hpp"
#include "osr/ros/ros_messages.hpp"
#include "osr/ros/stream_options.hpp"

namespace osr::ros {

class MessageObserver : public HeadObserver {
 public:
  // `world_from_robot`, when given, says where the robot stands (a simulation knows; a real
  // robot's odometry); otherwise world = robot. `body_frames`, when given, adds the robot's
  // own frames (its hands and hand-eye cameras from the arm joints, robot/body_frames.hpp) to
  // every tf message.
  using BodyFrames = std::function<std::vector<geometry::NamedFrame>()>;
  // The fixed frames of StreamOptions::robot_frames as a source (none when empty).
  static BodyFrames fixed_frames(std::vector<geometry::NamedFrame> frames);
  MessageObserver(const head::SensorHead& head, MessageWriter& writer, const ::ros::Time& base,
                  FrameIds frames = {}, std::function<Eigen::Isometry3d()> world_from_robot = {},
                  BodyFrames body_frames = {});

  void on_scan(const lrf::RawScanLine& line) override;
  void on_frame(const head::StereoFrame& frame) override;
  void on_angles(const geometry::MotorAngles& angles, head::Duration time) override;

  // An assembled tilt scan in Σr at head time `time_s`, with its measurement when there is one.
  void on_cloud(const PointGrid& grid, const cloud::ScanMeasurement* measurement, double time_s);
  void on_state(const std::string& state, double time_s);
  // What the work on the head shows (a pipeline's detections, target and measured bottles).
  void on_markers(const MarkerSet& markers, double time_s);

  const StreamCounts& counts() const { return counts_; }
  const ::ros::Time& base() const { return base_; }

 private:
  void write_tf(const geometry::MotorAngles& angles, const ::ros::Time& stamp);

  const head::SensorHead& head_;
  MessageWriter& writer_;
  ::ros::Time base_;
  FrameIds frames_;
  std::function<Eigen::Isometry3d()> world_from_robot_;
  BodyFrames body_frames_;
  StreamCounts counts_;
};

}  // namespace osr::ros
