// osr record's bag read back through the rosbag API: the topics, their types, counts that agree
// with what was streamed, stamps that follow the head's clock; bad bags give one InputError.

#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include <filesystem>
#include <fstream>

#include "osr/io/config_error.hpp"
#include "osr/ros/bag_reader.hpp"
#include "osr/ros/bag_record.hpp"
#include "osr/ros/ros_test_util.hpp"

namespace osr::ros {
namespace {

namespace fs = std::filesystem;

class BagTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::make_test_dir(); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

StreamOptions short_stream() {
  StreamOptions o;
  o.sweep.lines = 12;
  o.frame_every_lines = 3;
  o.duration_s = 2.0;  // whole sweeps: one of 12 lines (about 4 s of head time)
  return o;
}

TEST_F(BagTest, RecordingHoldsEveryTopicWithItsTypeCountAndStamps) {
  auto head = testing::small_simulated_head();
  const std::string path = (dir_ / "street.bag").string();
  const RecordReport r = record_bag(*head, path, short_stream());
  EXPECT_GE(r.head_seconds, 2.0);
  EXPECT_GE(r.counts.clouds, 1);
  EXPECT_GE(r.counts.scans, 12);
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  const auto topics = bag_summary(path);
  const auto expect = [&](const char* topic, const char* type, int count) {
    ASSERT_TRUE(topics.count(topic)) << topic;
    EXPECT_EQ(topics.at(topic).type, type) << topic;
    EXPECT_EQ(topics.at(topic).count, count) << topic;
  };
  expect("/osr/scan", "sensor_msgs/LaserScan", r.counts.scans);
  expect("/osr/cloud", "sensor_msgs/PointCloud2", r.counts.clouds);
  expect("/osr/left/image_raw", "sensor_msgs/Image", r.counts.frames);
  expect("/osr/right/image_raw", "sensor_msgs/Image", r.counts.frames);
  expect("/osr/left/camera_info", "sensor_msgs/CameraInfo", r.counts.frames);
  expect("/osr/right/camera_info", "sensor_msgs/CameraInfo", r.counts.frames);
  expect("/tf", "tf2_msgs/TFMessage", r.counts.transforms);
  expect("/osr/markers", "visualization_msgs/MarkerArray", r.counts.clouds);
  // Scans at least 100 ms apart on the head's clock (plus the tilt moves and frames between).
  const BagTopic& scans = topics.at("/osr/scan");
  const double per_scan = (scans.last_s - scans.first_s) / (scans.count - 1);
  EXPECT_GE(per_scan, 0.1);
  EXPECT_LT(per_scan, 0.5);

  const auto clouds = read_bag_clouds(path);
  ASSERT_EQ(static_cast<int>(clouds.size()), r.counts.clouds);
  EXPECT_EQ(clouds[0].grid.height, 12);
  EXPECT_EQ(clouds[0].grid.width, head->urg().last_step - head->urg().first_step + 1);
  EXPECT_GT(clouds[0].grid.count_valid(), clouds[0].grid.size() / 2);
  const auto images = read_bag_images(path, "/osr/left/image_raw", 1);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images[0].bgr.cols, 160);
  EXPECT_EQ(images[0].bgr.rows, 120);
}

TEST_F(BagTest, TheRobotsFramesGoIntoEveryTfWithTheHeads) {
  auto head = testing::small_simulated_head();
  const std::string path = (dir_ / "arms.bag").string();
  StreamOptions o = short_stream();
  o.measure = false;
  geometry::NamedFrame hand{"robot", "right_hand", geometry::Transform::Identity()};
  hand.parent_from_child.translation() = Eigen::Vector3d(0.5, -0.25, 0.3);
  o.robot_frames = {hand, {"right_hand", "right_hand_eye", geometry::Transform::Identity()}};
  const RecordReport r = record_bag(*head, path, o);
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  int messages = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/tf"))) {
    const auto tf = m.instantiate<tf2_msgs::TFMessage>();
    ASSERT_TRUE(tf);
    ASSERT_EQ(tf->transforms.size(), 6u);  // world → robot → lrf → 2 cameras, then the arm's
    EXPECT_EQ(tf->transforms[1].child_frame_id, "lrf");
    const geometry_msgs::TransformStamped& t = tf->transforms[4];
    EXPECT_EQ(t.header.frame_id, "robot");
    EXPECT_EQ(t.child_frame_id, "right_hand");
    EXPECT_EQ(t.header.stamp, tf->transforms[0].header.stamp);
    EXPECT_DOUBLE_EQ(t.transform.translation.y, -0.25);
    EXPECT_EQ(tf->transforms[5].child_frame_id, "right_hand_eye");
    ++messages;
  }
  EXPECT_EQ(messages, r.counts.transforms);
}

TEST_F(BagTest, NotABagAndAMissingTopicAreOneInputError) {
  const std::string junk = (dir_ / "junk.bag").string();
  std::ofstream(junk) << "this is not a bag\n";
  EXPECT_THROW(bag_summary(junk), io::InputError);
  EXPECT_THROW(read_bag_clouds(junk), io::InputError);
  EXPECT_THROW(bag_summary((dir_ / "absent.bag").string()), io::InputError);

  auto head = testing::small_simulated_head();
  const std::string path = (dir_ / "s.bag").string();
  StreamOptions o = short_stream();
  o.measure = false;
  record_bag(*head, path, o);
  EXPECT_THROW(read_bag_clouds(path, "/osr/nothing"), io::InputError);
  EXPECT_THROW(read_bag_clouds(path, "/osr/scan"), io::InputError);  // not a PointCloud2
}

}  // namespace
}  // namespace osr::ros
