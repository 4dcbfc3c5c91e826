#pragma once
// osr's values as ROS 1 messages and back: a URG line as sensor_msgs/LaserScan, a tilt scan's
// point grid as sensor_msgs/PointCloud2 (organised, x y z float32 + label uint32), camera
// images as sensor_msgs/Image (bgr8) with their CameraInfo, the head's frames (Table 1) as tf2
// transforms from the motor angles, and the measured bottles as visualization_msgs markers.
// Pure conversions: no node, no I/O.

#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/MarkerArray.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/core/point_grid.hpp"
#include "osr/core/urg_parameters.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/geometry/named_frame.hpp"
#include "osr/lrf/raw_tilt_scan.hpp"
#include "osr/ros/marker_set.hpp"

namespace osr::ros {

// The frame ids of Table 1 on ROS; tf's tree is world → robot → lrf → camera_left/right.
struct FrameIds {
  std::string world = "world";
  std::string robot = "robot";
  std::string lrf = "lrf";
  std::string left_camera = "camera_left";    // optical: z along the axis, x right, y down
  std::string right_camera = "camera_right";  // optical
};

// A head time (seconds since the head was opened) on the ROS clock: base + t.
::ros::Time to_stamp(double head_seconds, const ::ros::Time& base);

// One URG line in Σl: angle_min/max from the steps, ranges in metres, the URG's error codes
// (< DMIN) and ranges beyond DMAX as NaN (REP 117: no measurement).
sensor_msgs::LaserScan to_laser_scan(const lrf::RawScanLine& line, int first_step,
                                     const UrgParameters& urg, const std::string& frame_id,
                                     const ::ros::Time& stamp);

// The grid in Σr, organised (height J, width I), NaN holes kept (is_dense false); a `label`
// field when the grid has labels.
sensor_msgs::PointCloud2 to_point_cloud(const PointGrid& grid, const std::string& frame_id,
                                        const ::ros::Time& stamp);
// Back: needs float32 x, y, z (any order, any padding); a uint32 `label` field when present.
// Throws osr::ContractViolation naming what is missing when the message cannot be read.
PointGrid from_point_cloud(const sensor_msgs::PointCloud2& cloud);

// A CV_8UC3 BGR image as bgr8; back from bgr8, rgb8 or mono8 to CV_8UC3 BGR (a copy).
sensor_msgs::Image to_image(const cv::Mat& bgr, const std::string& frame_id,
                            const ::ros::Time& stamp);
cv::Mat from_image(const sensor_msgs::Image& image);

// plumb_bob camera_info of a camera of the rig; the right camera's projection carries
// Tx = −f_x·baseline (ROS's stereo convention for a rectified pair).
sensor_msgs::CameraInfo to_camera_info(const geometry::CameraIntrinsics& intrinsics,
                                       double tx_baseline_m, const std::string& frame_id,
                                       const ::ros::Time& stamp);

// world → robot, robot → lrf (H^r_l at `angles`), lrf → both cameras (H^l_c).
std::vector<geometry_msgs::TransformStamped> head_transforms(
    const geometry::HeadGeometry& head, const geometry::MotorAngles& angles,
    const Eigen::Isometry3d& world_from_robot, const FrameIds& frames, const ::ros::Time& stamp);

// Further frames by name (the robot's hands and hand-eye cameras, robot/body_frames.hpp).
std::vector<geometry_msgs::TransformStamped> frame_transforms(
    const std::vector<geometry::NamedFrame>& frames, const ::ros::Time& stamp);

// A marker set: a DELETEALL first so old ones vanish, then each bottle as a cylinder along its
// axis (namespace "osr_bottles") and each point as a sphere (namespace "osr_points"; a
// detection yellow, the pursued target orange), each followed by its text label.
visualization_msgs::MarkerArray to_markers(const MarkerSet& set, const std::string& frame_id,
                                           const ::ros::Time& stamp);

// The measured floor-standing or lying bottles of a tilt scan as to_markers' cylinders in Σr,
// labelled "standing|lying r=… l=…".
visualization_msgs::MarkerArray bottle_markers(const cloud::ScanMeasurement& measurement,
                                               const std::string& frame_id,
                                               const ::ros::Time& stamp);

}  // namespace osr::ros
