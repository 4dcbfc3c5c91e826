#include "osr/ros/message_observer.hpp"

namespace osr::ros {

MessageObserver::MessageObserver(const head::SensorHead& head, MessageWriter& writer,
                                 const ::ros::Time& base, FrameIds frames,
                                 std::function<Eigen::Isometry3d()> world_from_robot,
                                 BodyFrames body_frames)
    : head_(head),
      writer_(writer),
      base_(base),
      frames_(std::move(frames)),
      world_from_robot_(std::move(world_from_robot)),
      body_frames_(std::move(body_frames)) {}

MessageObserver::BodyFrames MessageObserver::fixed_frames(
    std::vector<geometry::NamedFrame> frames) {
  if (frames.empty()) return {};
  return [frames = std::move(frames)] { return frames; };
}

void MessageObserver::write_tf(const geometry::MotorAngles& angles, const ::ros::Time& stamp) {
  tf2_msgs::TFMessage tf;
  const Eigen::Isometry3d world_from_robot =
      world_from_robot_ ? world_from_robot_() : Eigen::Isometry3d::Identity();
  tf.transforms = head_transforms(head_.geometry(), angles, world_from_robot, frames_, stamp);
  if (body_frames_)
    for (geometry_msgs::TransformStamped& t : frame_transforms(body_frames_(), stamp))
      tf.transforms.push_back(std::move(t));
  writer_.write(Topics::kTf, tf);
  ++counts_.transforms;
}

void MessageObserver::on_scan(const lrf::RawScanLine& line) {
  const ::ros::Time stamp = to_stamp(line.time_s, base_);
  write_tf({line.pan, line.tilt_start, line.roll}, stamp);
  writer_.write(Topics::kScan,
                to_laser_scan(line, head_.urg().first_step, head_.urg(), frames_.lrf, stamp));
  ++counts_.scans;
}

void MessageObserver::on_frame(const head::StereoFrame& frame) {
  const ::ros::Time stamp = to_stamp(head::to_seconds(frame.time), base_);
  const geometry::HeadGeometry& g = head_.geometry();
  write_tf(frame.angles, stamp);
  writer_.write(Topics::kLeftImage, to_image(frame.left, frames_.left_camera, stamp));
  writer_.write(Topics::kLeftInfo,
                to_camera_info(g.left_intrinsics, 0.0, frames_.left_camera, stamp));
  writer_.write(Topics::kRightImage, to_image(frame.right, frames_.right_camera, stamp));
  writer_.write(Topics::kRightInfo, to_camera_info(g.right_intrinsics, g.stereo_rig().baseline(),
                                                   frames_.right_camera, stamp));
  ++counts_.frames;
}

void MessageObserver::on_angles(const geometry::MotorAngles& angles, head::Duration time) {
  write_tf(angles, to_stamp(head::to_seconds(time), base_));
}

void MessageObserver::on_cloud(const PointGrid& grid, const cloud::ScanMeasurement* measurement,
                               double time_s) {
  const ::ros::Time stamp = to_stamp(time_s, base_);
  writer_.write(Topics::kCloud, to_point_cloud(grid, frames_.robot, stamp));
  ++counts_.clouds;
  if (measurement)
    writer_.write(Topics::kMarkers, bottle_markers(*measurement, frames_.robot, stamp));
}

void MessageObserver::on_state(const std::string& state, double time_s) {
  std_msgs::String message;
  message.data = state;
  writer_.write(Topics::kState, message, to_stamp(time_s, base_));
}

void MessageObserver::on_markers(const MarkerSet& markers, double time_s) {
  writer_.write(Topics::kMarkers, to_markers(markers, frames_.robot, to_stamp(time_s, base_)));
}

}  // namespace osr::ros
