#include "osr/ros/bag_writer.hpp"

#include <rosbag/bag.h>

#include <cstdio>
#include <filesystem>

#include "osr/io/config_error.hpp"

namespace osr::ros {
namespace {

// The stamp a message is recorded at: its header's, or (tf) its first transform's.
::ros::Time stamp_of(const tf2_msgs::TFMessage& m) {
  return m.transforms.empty() ? ::ros::Time(0, 1) : m.transforms.front().header.stamp;
}
::ros::Time stamp_of(const visualization_msgs::MarkerArray& m) {
  return m.markers.empty() ? ::ros::Time(0, 1) : m.markers.front().header.stamp;
}
template <typename M>
::ros::Time stamp_of(const M& m) {
  return m.header.stamp;
}

}  // namespace

BagWriter::BagWriter(std::string path) : path_(std::move(path)), temporary_(path_ + ".tmp") {
  bag_ = std::make_unique<rosbag::Bag>();
  try {
    bag_->open(temporary_, rosbag::bagmode::Write);
    bag_->setCompression(rosbag::compression::LZ4);
  } catch (const rosbag::BagException& e) {
    throw io::InputError(path_, "", std::string("cannot write the bag: ") + e.what());
  }
}

BagWriter::~BagWriter() {
  if (!bag_) return;
  bag_->close();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void BagWriter::write(const std::string& t, const sensor_msgs::LaserScan& m) {
  bag_->write(t, stamp_of(m), m);
}
void BagWriter::write(const std::string& t, const sensor_msgs::PointCloud2& m) {
  bag_->write(t, stamp_of(m), m);
}
void BagWriter::write(const std::string& t, const sensor_msgs::Image& m) {
  bag_->write(t, stamp_of(m), m);
}
void BagWriter::write(const std::string& t, const sensor_msgs::CameraInfo& m) {
  bag_->write(t, stamp_of(m), m);
}
void BagWriter::write(const std::string& t, const tf2_msgs::TFMessage& m) {
  bag_->write(t, stamp_of(m), m);
}
void BagWriter::write(const std::string& t, const visualization_msgs::MarkerArray& m) {
  bag_->write(t, stamp_of(m), m);
}
void BagWriter::write(const std::string& t, const std_msgs::String& m, const ::ros::Time& stamp) {
  bag_->write(t, stamp, m);
}

void BagWriter::commit() {
  bag_->close();
  bag_.reset();
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) {
    std::filesystem::remove(temporary_, ec);
    throw io::InputError(path_, "", "cannot replace the bag: " + ec.message());
  }
}

}  // namespace osr::ros
