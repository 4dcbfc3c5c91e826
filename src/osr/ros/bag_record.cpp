#include "osr/ros/bag_record.hpp"

#include <ros/time.h>

#include "osr/core/error.hpp"
#include "osr/ros/bag_writer.hpp"
#include "osr/ros/head_stream.hpp"
#include "osr/ros/message_memory.hpp"

namespace osr::ros {

RecordReport record_bag(head::SensorHead& head, const std::string& path,
                        const StreamOptions& options,
                        std::function<Eigen::Isometry3d()> world_from_robot) {
  require_valid(options, "record_bag");
  keep_message_memory();
  OSR_CHECK(options.duration_s > 0, "record_bag: a recording needs a duration");
  const double start_s = head::to_seconds(head.now());
  const ::ros::Time base(::ros::WallTime::now().toSec() - start_s);
  BagWriter bag(path);
  MessageObserver observer(head, bag, base, {}, std::move(world_from_robot),
                           MessageObserver::fixed_frames(options.robot_frames));
  RecordReport report;
  report.counts = stream_head(head, observer, options);
  report.head_seconds = head::to_seconds(head.now()) - start_s;
  bag.commit();
  return report;
}

}  // namespace osr::ros
