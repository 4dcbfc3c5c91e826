// The conversions against known values: URG step angles and error codes, organised clouds with
// holes and labels both ways, images, the stereo camera_info convention and the tf tree.

#include "osr/ros/ros_messages.hpp"

#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>

#include "osr/core/error.hpp"
#include "osr/core/units.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/ros/ros_test_util.hpp"

namespace osr::ros {
namespace {

const ::ros::Time kStamp(100, 250000000);

TEST(RosMessagesTest, LaserScanHasTheUrgStepAnglesAndNoMeasurementAsNaN) {
  const UrgParameters urg;
  lrf::RawScanLine line;
  line.ranges_mm = {1000, 3, 1500, 6000};  // 3: an error code, 6000: beyond DMAX
  const auto scan = to_laser_scan(line, 384, urg, "lrf", kStamp);
  EXPECT_EQ(scan.header.frame_id, "lrf");
  EXPECT_EQ(scan.header.stamp, kStamp);
  EXPECT_FLOAT_EQ(scan.angle_min, 0.0f);  // the front step
  EXPECT_NEAR(scan.angle_max, 3 * 2 * M_PI / 1024, 1e-6);
  EXPECT_NEAR(scan.angle_increment, 2 * M_PI / 1024, 1e-7);
  EXPECT_FLOAT_EQ(scan.scan_time, 0.1f);
  ASSERT_EQ(scan.ranges.size(), 4u);
  EXPECT_FLOAT_EQ(scan.ranges[0], 1.0f);
  EXPECT_TRUE(std::isnan(scan.ranges[1]));
  EXPECT_FLOAT_EQ(scan.ranges[2], 1.5f);
  EXPECT_TRUE(std::isnan(scan.ranges[3]));
}

TEST(RosMessagesTest, PointCloudKeepsTheGridItsHolesAndLabelsBothWays) {
  PointGrid grid(3, 2);
  grid.labels.assign(6, 0);
  for (int k = 0; k < 6; ++k) {
    if (k == 4) continue;  // a hole
    grid.points[k] = Eigen::Vector3f(0.1f * k, -0.2f * k, 0.05f);
    grid.labels[k] = 100u + k;
  }
  const auto cloud = to_point_cloud(grid, "robot", kStamp);
  EXPECT_EQ(cloud.width, 3u);
  EXPECT_EQ(cloud.height, 2u);
  EXPECT_FALSE(cloud.is_dense);
  ASSERT_EQ(cloud.fields.size(), 4u);
  EXPECT_EQ(cloud.fields[3].name, "label");
  const PointGrid back = from_point_cloud(cloud);
  ASSERT_EQ(back.width, 3);
  ASSERT_EQ(back.height, 2);
  ASSERT_TRUE(back.has_labels());
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(back.labels[k], grid.labels[k]);
    if (k == 4)
      EXPECT_FALSE(back.points[k].allFinite());
    else
      EXPECT_TRUE(back.points[k].isApprox(grid.points[k]));
  }
}

TEST(RosMessagesTest, PointCloudWithoutXyzIsRefused) {
  sensor_msgs::PointCloud2 cloud = to_point_cloud(PointGrid(2, 2), "robot", kStamp);
  cloud.fields[2].name = "intensity";
  EXPECT_THROW(from_point_cloud(cloud), ContractViolation);
  cloud = to_point_cloud(PointGrid(2, 2), "robot", kStamp);
  cloud.data.resize(cloud.data.size() / 2);  // truncated
  EXPECT_THROW(from_point_cloud(cloud), ContractViolation);
}

TEST(RosMessagesTest, ImagesRoundTripInBgrAndRgbIsSwapped) {
  cv::Mat bgr(4, 5, CV_8UC3, cv::Scalar(10, 20, 30));
  bgr.at<cv::Vec3b>(2, 3) = {1, 2, 3};
  const auto image = to_image(bgr, "camera_left", kStamp);
  EXPECT_EQ(image.encoding, sensor_msgs::image_encodings::BGR8);
  EXPECT_EQ(image.step, 15u);
  EXPECT_EQ(cv::norm(from_image(image), bgr, cv::NORM_INF), 0.0);
  sensor_msgs::Image rgb = image;
  rgb.encoding = sensor_msgs::image_encodings::RGB8;
  EXPECT_EQ(from_image(rgb).at<cv::Vec3b>(2, 3), cv::Vec3b(3, 2, 1));
  rgb.encoding = "32FC1";
  EXPECT_THROW(from_image(rgb), ContractViolation);
}

TEST(RosMessagesTest, CameraInfoFollowsRosStereoConvention) {
  const geometry::HeadGeometry head = io::default_head_geometry();
  const auto info = to_camera_info(head.right_intrinsics, 0.12, "camera_right", kStamp);
  EXPECT_EQ(info.distortion_model, "plumb_bob");
  EXPECT_DOUBLE_EQ(info.K[0], head.right_intrinsics.fx());
  EXPECT_DOUBLE_EQ(info.K[2], head.right_intrinsics.cx);
  EXPECT_DOUBLE_EQ(info.P[3], -head.right_intrinsics.fx() * 0.12);
  EXPECT_EQ(info.width, static_cast<std::uint32_t>(head.right_intrinsics.width));
}

TEST(RosMessagesTest, TransformsChainToTheHeadGeometry) {
  const geometry::HeadGeometry head = io::default_head_geometry();
  const geometry::MotorAngles angles{10 * kDeg, 25 * kDeg, -5 * kDeg};
  Eigen::Isometry3d world_from_robot = Eigen::Isometry3d::Identity();
  world_from_robot.translate(Eigen::Vector3d(1, 2, 0));
  const auto tf = head_transforms(head, angles, world_from_robot, {}, kStamp);
  ASSERT_EQ(tf.size(), 4u);
  EXPECT_EQ(tf[1].header.frame_id, "robot");
  EXPECT_EQ(tf[1].child_frame_id, "lrf");
  const auto& t = tf[1].transform;
  const Eigen::Quaterniond q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
  Eigen::Isometry3d robot_from_lrf = Eigen::Isometry3d::Identity();
  robot_from_lrf.linear() = q.toRotationMatrix();
  robot_from_lrf.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  EXPECT_TRUE(robot_from_lrf.isApprox(head.kinematics.robot_from_lrf(angles), 1e-9));
  EXPECT_DOUBLE_EQ(tf[0].transform.translation.y, 2.0);
  EXPECT_EQ(tf[2].child_frame_id, "camera_left");
  EXPECT_EQ(tf[3].child_frame_id, "camera_right");
}

TEST(RosMessagesTest, NamedFramesBecomeTransformsWithTheirParentChildAndPose) {
  geometry::NamedFrame hand{"robot", "right_hand", Eigen::Isometry3d::Identity()};
  hand.parent_from_child.translate(Eigen::Vector3d(0.5, -0.2, 0.3));
  hand.parent_from_child.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  const auto tf = frame_transforms({hand, {"right_hand", "right_hand_eye", {}}}, kStamp);
  ASSERT_EQ(tf.size(), 2u);
  EXPECT_EQ(tf[0].header.frame_id, "robot");
  EXPECT_EQ(tf[0].child_frame_id, "right_hand");
  EXPECT_EQ(tf[0].header.stamp, kStamp);
  EXPECT_DOUBLE_EQ(tf[0].transform.translation.y, -0.2);
  const auto& r = tf[0].transform.rotation;
  const Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
  EXPECT_TRUE(q.toRotationMatrix().isApprox(hand.parent_from_child.linear(), 1e-12));
  EXPECT_EQ(tf[1].header.frame_id, "right_hand");
  EXPECT_EQ(tf[1].child_frame_id, "right_hand_eye");
}

TEST(RosMessagesTest, BottleMarkersClearOldOnesAndCarryThePosture) {
  cloud::ScanMeasurement m;
  cloud::ScanObject o;
  o.posture.center = {1.0, 0.2, 0.03};
  o.posture.axis = Eigen::Vector3d::UnitX();
  o.posture.radius = 0.033;
  o.posture.length = 0.2;
  m.objects.push_back(o);
  const auto markers = bottle_markers(m, "robot", kStamp);
  ASSERT_EQ(markers.markers.size(), 3u);  // DELETEALL, cylinder, text
  EXPECT_EQ(markers.markers[0].action, visualization_msgs::Marker::DELETEALL);
  const auto& c = markers.markers[1];
  EXPECT_DOUBLE_EQ(c.scale.x, 0.066);
  EXPECT_DOUBLE_EQ(c.scale.z, 0.2);
  // The cylinder's z axis turned onto the bottle's axis (x).
  const Eigen::Quaterniond q(c.pose.orientation.w, c.pose.orientation.x, c.pose.orientation.y,
                             c.pose.orientation.z);
  EXPECT_TRUE((q * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-9));
}

TEST(RosMessagesTest, MarkerSetPointsAreLabelledSpheresAfterTheBottles) {
  MarkerSet set;
  cloud::BottlePosture b;
  b.center = {1.0, 0.0, 0.03};
  b.axis = Eigen::Vector3d::UnitY();
  b.radius = 0.04;
  b.length = 0.24;
  set.bottles.push_back({b, "target 0"});
  set.points.push_back({MarkedPoint::Kind::kDetection, {2.0, -0.5, 0.03}, "detection"});
  set.points.push_back({MarkedPoint::Kind::kTarget, {1.5, 0.5, 0.03}, "target 1 track"});
  const auto markers = to_markers(set, "robot", kStamp);
  ASSERT_EQ(markers.markers.size(), 7u);  // DELETEALL, cylinder + text, 2 × (sphere + text)
  EXPECT_EQ(markers.markers[2].text, "target 0");
  const auto& detection = markers.markers[3];
  EXPECT_EQ(detection.ns, "osr_points");
  EXPECT_EQ(detection.type, visualization_msgs::Marker::SPHERE);
  EXPECT_EQ(detection.header.frame_id, "robot");
  EXPECT_DOUBLE_EQ(detection.pose.position.x, 2.0);
  EXPECT_DOUBLE_EQ(detection.pose.position.y, -0.5);
  EXPECT_EQ(markers.markers[4].type, visualization_msgs::Marker::TEXT_VIEW_FACING);
  EXPECT_EQ(markers.markers[4].text, "detection");
  const auto& target = markers.markers[5];
  EXPECT_NE(target.id, detection.id);
  EXPECT_LT(target.color.g, detection.color.g);  // orange, not yellow
  EXPECT_EQ(markers.markers[6].text, "target 1 track");
}

}  // namespace
}  // namespace osr::ros
