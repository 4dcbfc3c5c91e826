#pragma once
// A MessageWriter into a rosbag file (the rosbag C++ API: no master needed). Written to
// `path`.tmp and renamed onto `path` by commit(), so an interrupted recording never replaces
// what the user had; without commit() the temporary is removed.

#include <memory>
#include <string>

#include "osr/ros/message_writer.hpp"

namespace rosbag {
class Bag;
}

namespace osr::ros {

class BagWriter : public MessageWriter {
 public:
  // Throws io::InputError when the temporary cannot be created.
  explicit BagWriter(std::string path);
  ~BagWriter() override;

  void write(const std::string& topic, const sensor_msgs::LaserScan& m) override;
  void write(const std::string& topic, const sensor_msgs::PointCloud2& m) override;
  void write(const std::string& topic, const sensor_msgs::Image& m) override;
  void write(const std::string& topic, const sensor_msgs::CameraInfo& m) override;
  void write(const std::string& topic, const tf2_msgs::TFMessage& m) override;
  void write(const std::string& topic, const visualization_msgs::MarkerArray& m) override;
  void write(const std::string& topic, const std_msgs::String& m,
             const ::ros::Time& stamp) override;

  // Closes the bag and renames it onto the path. Throws io::InputError when that fails.
  void commit();

 private:
  std::string path_, temporary_;
  std::unique_ptr<rosbag::Bag> bag_;
};

}  // namespace osr::ros
