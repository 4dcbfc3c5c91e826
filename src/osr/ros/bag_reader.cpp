#include "osr/ros/bag_reader.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <filesystem>

#include "osr/core/error.hpp"
#include "osr/io/config_error.hpp"
#include "osr/ros/ros_messages.hpp"

namespace osr::ros {
namespace {

void open_bag(rosbag::Bag& bag, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw io::InputError(path, "", "not a file");
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw io::InputError(path, "", std::string("not a readable ROS bag: ") + e.what());
  }
}

// Runs `each` on every message of `topic` (in time order), turning the bag's and the message
// readers' errors into one InputError line.
template <typename Each>
int for_each_message(const std::string& path, const std::string& topic, Each each) {
  rosbag::Bag bag;
  open_bag(bag, path);
  int n = 0;
  try {
    rosbag::View view(bag, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& m : view) {
      ++n;
      if (!each(m)) break;
    }
  } catch (const rosbag::BagException& e) {
    throw io::InputError(path, topic, std::string("cannot read the bag: ") + e.what());
  } catch (const ContractViolation& e) {
    throw io::InputError(path, topic, e.what());
  }
  if (n == 0) throw io::InputError(path, topic, "the bag holds no readable message on this topic");
  return n;
}

}  // namespace

std::map<std::string, BagTopic> bag_summary(const std::string& path) {
  rosbag::Bag bag;
  open_bag(bag, path);
  std::map<std::string, BagTopic> topics;
  try {
    rosbag::View view(bag);
    for (const rosbag::MessageInstance& m : view) {
      BagTopic& t = topics[m.getTopic()];
      const double s = m.getTime().toSec();
      if (t.count == 0) t.first_s = s;
      t.type = m.getDataType();
      t.last_s = s;
      ++t.count;
    }
  } catch (const rosbag::BagException& e) {
    throw io::InputError(path, "", std::string("cannot read the bag: ") + e.what());
  }
  return topics;
}

std::vector<BagCloud> read_bag_clouds(const std::string& path, const std::string& topic) {
  std::vector<BagCloud> clouds;
  for_each_message(path, topic, [&](const rosbag::MessageInstance& m) {
    const auto cloud = m.instantiate<sensor_msgs::PointCloud2>();
    if (!cloud) throw io::InputError(path, topic, "is not sensor_msgs/PointCloud2");
    clouds.push_back({cloud->header.stamp.toSec(), from_point_cloud(*cloud)});
    return true;
  });
  return clouds;
}

std::vector<BagImage> read_bag_images(const std::string& path, const std::string& topic,
                                      int limit) {
  std::vector<BagImage> images;
  for_each_message(path, topic, [&](const rosbag::MessageInstance& m) {
    const auto image = m.instantiate<sensor_msgs::Image>();
    if (!image) throw io::InputError(path, topic, "is not sensor_msgs/Image");
    images.push_back({image->header.stamp.toSec(), from_image(*image)});
    return limit == 0 || static_cast<int>(images.size()) < limit;
  });
  return images;
}

}  // namespace osr::ros
