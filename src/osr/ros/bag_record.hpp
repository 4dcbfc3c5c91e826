#pragma once
// `osr record`: streams a head (head_stream.hpp) into a bag for `duration_s` of the head's
// time — simulated seconds on the simulated head — with no master running. The bag appears
// at `path` only when the recording has ended well.

#include <Eigen/Geometry>
#include <functional>
#include <string>

#include "osr/ros/stream_options.hpp"

namespace osr::ros {

struct RecordReport {
  StreamCounts counts;
  double head_seconds = 0;  // head time recorded
};

// Stamps are the wall clock at the start + the head's time. Throws io::InputError when the bag
// cannot be written.
RecordReport record_bag(head::SensorHead& head, const std::string& path,
                        const StreamOptions& options,
                        std::function<Eigen::Isometry3d()> world_from_robot = {});

}  // namespace osr::ros
