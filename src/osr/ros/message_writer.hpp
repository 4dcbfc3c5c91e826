#pragma once
// Where the messages go: a running node's publishers (node_writer) or a bag file (bag_writer).
// One overload per message type osr sends, each with its topic and stamp, so the code that
// makes the messages (ros_observer) does not care which.

#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

namespace osr::ros {

// The topics of osr on ROS (docs/ros.md).
struct Topics {
  static constexpr const char* kScan = "/osr/scan";                 // sensor_msgs/LaserScan
  static constexpr const char* kCloud = "/osr/cloud";               // sensor_msgs/PointCloud2
  static constexpr const char* kLeftImage = "/osr/left/image_raw";  // sensor_msgs/Image
  static constexpr const char* kLeftInfo = "/osr/left/camera_info";
  static constexpr const char* kRightImage = "/osr/right/image_raw";
  static constexpr const char* kRightInfo = "/osr/right/camera_info";
  static constexpr const char* kTf = "/tf";                     // tf2_msgs/TFMessage
  static constexpr const char* kMarkers = "/osr/markers";       // visualization_msgs/MarkerArray
  static constexpr const char* kState = "/osr/state";           // std_msgs/String
  static constexpr const char* kCmdAngles = "/osr/cmd/angles";  // geometry_msgs/Vector3 (rad)
  static constexpr const char* kCmdRun = "/osr/cmd/run";        // std_msgs/Bool
};

class MessageWriter {
 public:
  virtual ~MessageWriter() = default;
  virtual void write(const std::string& topic, const sensor_msgs::LaserScan& m) = 0;
  virtual void write(const std::string& topic, const sensor_msgs::PointCloud2& m) = 0;
  virtual void write(const std::string& topic, const sensor_msgs::Image& m) = 0;
  virtual void write(const std::string& topic, const sensor_msgs::CameraInfo& m) = 0;
  virtual void write(const std::string& topic, const tf2_msgs::TFMessage& m) = 0;
  virtual void write(const std::string& topic, const visualization_msgs::MarkerArray& m) = 0;
  // std_msgs/String has no header: the stamp is given (a bag records it).
  virtual void write(const std::string& topic, const std_msgs::String& m,
                     const ::ros::Time& stamp) = 0;
};

}  // namespace osr::ros
