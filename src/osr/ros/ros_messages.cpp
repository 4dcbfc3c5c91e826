#include "osr/ros/ros_messages.hpp"

#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"

namespace osr::ros {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

geometry_msgs::TransformStamped to_transform(const Eigen::Isometry3d& parent_from_child,
                                             const std::string& parent, const std::string& child,
                                             const ::ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  const Eigen::Vector3d p = parent_from_child.translation();
  const Eigen::Quaterniond q(parent_from_child.rotation());
  t.transform.translation.x = p.x();
  t.transform.translation.y = p.y();
  t.transform.translation.z = p.z();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

const sensor_msgs::PointField* find_field(const sensor_msgs::PointCloud2& cloud,
                                          const std::string& name) {
  for (const auto& f : cloud.fields)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace

::ros::Time to_stamp(double head_seconds, const ::ros::Time& base) {
  return base + ::ros::Duration(head_seconds);
}

sensor_msgs::LaserScan to_laser_scan(const lrf::RawScanLine& line, int first_step,
                                     const UrgParameters& urg, const std::string& frame_id,
                                     const ::ros::Time& stamp) {
  OSR_CHECK(!line.ranges_mm.empty(), "to_laser_scan: the line has no ranges");
  sensor_msgs::LaserScan scan;
  scan.header.stamp = stamp;
  scan.header.frame_id = frame_id;
  const int last_step = first_step + static_cast<int>(line.ranges_mm.size()) - 1;
  scan.angle_min = static_cast<float>(urg.step_angle(first_step));
  scan.angle_max = static_cast<float>(urg.step_angle(last_step));
  scan.angle_increment = static_cast<float>(2.0 * M_PI / urg.angular_resolution);
  scan.scan_time = static_cast<float>(urg.scan_period_s());
  scan.time_increment = static_cast<float>(urg.scan_period_s() / urg.angular_resolution);
  scan.range_min = static_cast<float>(urg.min_range_mm * 1e-3);
  scan.range_max = static_cast<float>(urg.max_range_mm * 1e-3);
  scan.ranges.reserve(line.ranges_mm.size());
  for (std::uint16_t mm : line.ranges_mm)
    scan.ranges.push_back(
        mm < urg.min_range_mm || mm > urg.max_range_mm ? kNaN : static_cast<float>(mm * 1e-3));
  return scan;
}

sensor_msgs::PointCloud2 to_point_cloud(const PointGrid& grid, const std::string& frame_id,
                                        const ::ros::Time& stamp) {
  OSR_CHECK(grid.consistent(), "to_point_cloud: the grid's sizes disagree");
  sensor_msgs::PointCloud2 cloud;
  cloud.header.stamp = stamp;
  cloud.header.frame_id = frame_id;
  cloud.height = static_cast<std::uint32_t>(grid.height);
  cloud.width = static_cast<std::uint32_t>(grid.width);
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  if (grid.has_labels())
    modifier.setPointCloud2Fields(
        4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z",
        1, sensor_msgs::PointField::FLOAT32, "label", 1, sensor_msgs::PointField::UINT32);
  else
    modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(grid.size());
  cloud.height = static_cast<std::uint32_t>(grid.height);  // resize() flattens to one row
  cloud.width = static_cast<std::uint32_t>(grid.width);
  cloud.row_step = cloud.width * cloud.point_step;
  cloud.is_dense = false;
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x");
  for (std::size_t i = 0; i < grid.size(); ++i, ++x) {
    x[0] = grid.points[i].x();
    x[1] = grid.points[i].y();
    x[2] = grid.points[i].z();
  }
  if (grid.has_labels()) {
    sensor_msgs::PointCloud2Iterator<std::uint32_t> label(cloud, "label");
    for (std::size_t i = 0; i < grid.size(); ++i, ++label) *label = grid.labels[i];
  }
  return cloud;
}

PointGrid from_point_cloud(const sensor_msgs::PointCloud2& cloud) {
  for (const char* name : {"x", "y", "z"}) {
    const sensor_msgs::PointField* f = find_field(cloud, name);
    OSR_CHECK(f != nullptr, std::string("PointCloud2 has no '") + name + "' field");
    OSR_CHECK(f->datatype == sensor_msgs::PointField::FLOAT32 && f->offset + 4 <= cloud.point_step,
              std::string("PointCloud2's '") + name + "' field is not float32 inside a point");
  }
  const std::size_t points = static_cast<std::size_t>(cloud.width) * cloud.height;
  OSR_CHECK(cloud.row_step >= cloud.width * cloud.point_step &&
                cloud.data.size() >= static_cast<std::size_t>(cloud.row_step) * cloud.height,
            "PointCloud2's data is shorter than width × height points");
  const sensor_msgs::PointField* label = find_field(cloud, "label");
  const bool labelled = label != nullptr && label->datatype == sensor_msgs::PointField::UINT32 &&
                        label->offset + 4 <= cloud.point_step;
  PointGrid grid(static_cast<int>(cloud.width), static_cast<int>(cloud.height));
  if (labelled) grid.labels.assign(points, 0);
  const std::uint32_t ox = find_field(cloud, "x")->offset, oy = find_field(cloud, "y")->offset,
                      oz = find_field(cloud, "z")->offset;
  for (std::uint32_t j = 0; j < cloud.height; ++j)
    for (std::uint32_t i = 0; i < cloud.width; ++i) {
      const std::uint8_t* p = cloud.data.data() + static_cast<std::size_t>(j) * cloud.row_step +
                              static_cast<std::size_t>(i) * cloud.point_step;
      float v[3];
      std::memcpy(&v[0], p + ox, 4);
      std::memcpy(&v[1], p + oy, 4);
      std::memcpy(&v[2], p + oz, 4);
      const std::size_t k = static_cast<std::size_t>(j) * cloud.width + i;
      grid.points[k] = Eigen::Vector3f(v[0], v[1], v[2]);
      if (labelled) std::memcpy(&grid.labels[k], p + label->offset, 4);
    }
  return grid;
}

sensor_msgs::Image to_image(const cv::Mat& bgr, const std::string& frame_id,
                            const ::ros::Time& stamp) {
  OSR_CHECK(bgr.type() == CV_8UC3, "to_image: the image must be CV_8UC3 BGR");
  sensor_msgs::Image image;
  image.header.stamp = stamp;
  image.header.frame_id = frame_id;
  image.height = static_cast<std::uint32_t>(bgr.rows);
  image.width = static_cast<std::uint32_t>(bgr.cols);
  image.encoding = sensor_msgs::image_encodings::BGR8;
  image.is_bigendian = 0;
  image.step = static_cast<std::uint32_t>(bgr.cols * 3);
  if (bgr.isContinuous()) {  // one pass, no zero-fill first
    image.data.assign(bgr.data, bgr.data + static_cast<std::size_t>(image.step) * image.height);
  } else {
    image.data.resize(static_cast<std::size_t>(image.step) * image.height);
    for (int r = 0; r < bgr.rows; ++r)
      std::memcpy(image.data.data() + static_cast<std::size_t>(r) * image.step, bgr.ptr(r),
                  image.step);
  }
  return image;
}

cv::Mat from_image(const sensor_msgs::Image& image) {
  namespace enc = sensor_msgs::image_encodings;
  const bool mono = image.encoding == enc::MONO8;
  OSR_CHECK(mono || image.encoding == enc::BGR8 || image.encoding == enc::RGB8,
            "Image encoding '" + image.encoding + "' is not bgr8, rgb8 or mono8");
  const std::size_t row = static_cast<std::size_t>(image.width) * (mono ? 1 : 3);
  OSR_CHECK(
      image.step >= row && image.data.size() >= static_cast<std::size_t>(image.step) * image.height,
      "Image data is shorter than height × step");
  const cv::Mat view(static_cast<int>(image.height), static_cast<int>(image.width),
                     mono ? CV_8UC1 : CV_8UC3, const_cast<std::uint8_t*>(image.data.data()),
                     image.step);
  cv::Mat bgr;
  if (mono)
    cv::cvtColor(view, bgr, cv::COLOR_GRAY2BGR);
  else if (image.encoding == enc::RGB8)
    cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  else
    bgr = view.clone();
  return bgr;
}

sensor_msgs::CameraInfo to_camera_info(const geometry::CameraIntrinsics& in, double tx_baseline_m,
                                       const std::string& frame_id, const ::ros::Time& stamp) {
  sensor_msgs::CameraInfo info;
  info.header.stamp = stamp;
  info.header.frame_id = frame_id;
  info.width = static_cast<std::uint32_t>(in.width);
  info.height = static_cast<std::uint32_t>(in.height);
  info.distortion_model = "plumb_bob";
  info.D = {in.distortion.k1, in.distortion.k2, in.distortion.p1, in.distortion.p2,
            in.distortion.k3};
  info.K = {in.fx(), 0, in.cx, 0, in.fy(), in.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {in.fx(), 0, in.cx, -in.fx() * tx_baseline_m, 0, in.fy(), in.cy, 0, 0, 0, 1, 0};
  return info;
}

std::vector<geometry_msgs::TransformStamped> head_transforms(
    const geometry::HeadGeometry& head, const geometry::MotorAngles& angles,
    const Eigen::Isometry3d& world_from_robot, const FrameIds& frames, const ::ros::Time& stamp) {
  return {
      to_transform(world_from_robot, frames.world, frames.robot, stamp),
      to_transform(head.kinematics.robot_from_lrf(angles), frames.robot, frames.lrf, stamp),
      to_transform(head.lrf_from_left_camera, frames.lrf, frames.left_camera, stamp),
      to_transform(head.lrf_from_right_camera, frames.lrf, frames.right_camera, stamp),
  };
}

std::vector<geometry_msgs::TransformStamped> frame_transforms(
    const std::vector<geometry::NamedFrame>& frames, const ::ros::Time& stamp) {
  std::vector<geometry_msgs::TransformStamped> out;
  out.reserve(frames.size());
  for (const geometry::NamedFrame& f : frames)
    out.push_back(to_transform(f.parent_from_child, f.parent, f.child, stamp));
  return out;
}

namespace {

visualization_msgs::Marker label_marker(const visualization_msgs::Marker& of, int id,
                                        const std::string& label) {
  visualization_msgs::Marker text = of;
  text.id = id;
  text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  text.pose.position.z += 0.15;
  text.pose.orientation = geometry_msgs::Quaternion();
  text.pose.orientation.w = 1;
  text.scale.x = text.scale.y = 0;
  text.scale.z = 0.06;
  text.text = label;
  return text;
}

}  // namespace

visualization_msgs::MarkerArray to_markers(const MarkerSet& set, const std::string& frame_id,
                                           const ::ros::Time& stamp) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame_id;
  clear.header.stamp = stamp;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  int id = 0;
  for (const MarkedBottle& bottle : set.bottles) {
    const cloud::BottlePosture& b = bottle.posture;
    visualization_msgs::Marker m;
    m.header.frame_id = frame_id;
    m.header.stamp = stamp;
    m.ns = "osr_bottles";
    m.id = id++;
    m.type = visualization_msgs::Marker::CYLINDER;  // its axis is the marker's z
    m.action = visualization_msgs::Marker::ADD;
    const Eigen::Quaterniond q =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b.axis.normalized());
    m.pose.position.x = b.center.x();
    m.pose.position.y = b.center.y();
    m.pose.position.z = b.center.z();
    m.pose.orientation.x = q.x();
    m.pose.orientation.y = q.y();
    m.pose.orientation.z = q.z();
    m.pose.orientation.w = q.w();
    m.scale.x = m.scale.y = 2 * b.radius;
    m.scale.z = b.length;
    m.color.r = 0.1f;
    m.color.g = 0.8f;
    m.color.b = 0.2f;
    m.color.a = 0.8f;
    array.markers.push_back(m);
    array.markers.push_back(label_marker(m, id++, bottle.label));
  }
  id = 0;
  for (const MarkedPoint& point : set.points) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame_id;
    m.header.stamp = stamp;
    m.ns = "osr_points";
    m.id = id++;
    m.type = visualization_msgs::Marker::SPHERE;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = point.position.x();
    m.pose.position.y = point.position.y();
    m.pose.position.z = point.position.z();
    m.pose.orientation.w = 1;
    m.scale.x = m.scale.y = m.scale.z = 0.08;
    const bool target = point.kind == MarkedPoint::Kind::kTarget;
    m.color.r = 1.0f;
    m.color.g = target ? 0.5f : 0.9f;
    m.color.b = 0.0f;
    m.color.a = 0.9f;
    array.markers.push_back(m);
    array.markers.push_back(label_marker(m, id++, point.label));
  }
  return array;
}

visualization_msgs::MarkerArray bottle_markers(const cloud::ScanMeasurement& measurement,
                                               const std::string& frame_id,
                                               const ::ros::Time& stamp) {
  MarkerSet set;
  for (const cloud::ScanObject& object : measurement.objects) {
    const cloud::BottlePosture& b = object.posture;
    char label[96];
    std::snprintf(label, sizeof label, "%s r=%.0fmm l=%.0fmm", b.standing ? "standing" : "lying",
                  b.radius * 1e3, b.length * 1e3);
    set.bottles.push_back({b, label});
  }
  return to_markers(set, frame_id, stamp);
}

}  // namespace osr::ros
