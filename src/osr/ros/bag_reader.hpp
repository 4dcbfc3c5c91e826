#pragma once
// Reads what `osr record` wrote back from a bag: the clouds (for `osr scan --input x.bag`),
// the stereo frames with their stamps, and a summary of topics, types and counts.

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"

namespace osr::ros {

struct BagTopic {
  std::string type;  // e.g. "sensor_msgs/LaserScan"
  int count = 0;
  double first_s = 0, last_s = 0;  // stamps (ROS time, seconds)
};

// topic → type and count. Throws io::InputError(path, "", why) when it is not a readable bag.
std::map<std::string, BagTopic> bag_summary(const std::string& path);

struct BagCloud {
  double stamp_s = 0;
  PointGrid grid;  // Σr as recorded (frame "robot")
};
// The PointCloud2 messages of `topic`, in time order. Throws io::InputError when the bag cannot
// be read, holds no such topic, or a cloud lacks x y z.
std::vector<BagCloud> read_bag_clouds(const std::string& path,
                                      const std::string& topic = "/osr/cloud");

struct BagImage {
  double stamp_s = 0;
  cv::Mat bgr;
};
// The Images of `topic` (e.g. "/osr/left/image_raw"), in time order; at most `limit` (0: all).
std::vector<BagImage> read_bag_images(const std::string& path, const std::string& topic,
                                      int limit = 0);

}  // namespace osr::ros
