#pragma once
// A head::SensorHead that replays a bag written by `osr record` (or `osr ros` through `rosbag
// record`): the stereo pairs (/osr/left|right/image_raw), the LRF lines (/osr/scan) and the
// motor angles (robot → lrf on /tf), in recorded order, the recorded stamps as the head's time.
// No ROS header here (C++20 code includes it; see CMakeLists.txt).
//
// Recorded data cannot be commanded, so the head answers honestly:
// - grab_stereo() and scan() return the next recorded pair or line after the head's clock and
//   set the clock to its stamp; what was recorded while nobody asked is passed over, as on a
//   live head. At the end of the recording they throw RecordingEnded.
// - a scan() that does not continue the lines it returned before starts at the first line of
//   the next recorded sweep (a sweep's lines lie between two /osr/cloud stamps), so a tilt
//   sweep of sweep_lines() lines is one recorded sweep: the cloud the recording assembled.
// - move_to() moves nothing: it returns zero time (nullopt outside the motors' limits, as any
//   head) and counts the command; angles() are the recorded angles at the clock.
// - wait() lets the clock run on over the recording.

#include <memory>
#include <stdexcept>
#include <string>

#include "osr/head/sensor_head.hpp"

namespace osr::ros {

// Thrown by grab_stereo() and scan() when the recording holds nothing more of that kind.
struct RecordingEnded : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class BagHead : public head::SensorHead {
 public:
  // `geometry` and `urg` are the head the bag was recorded with (its --config): the bag
  // carries the angles, not the head's mechanics. Throws io::InputError(path, topic, why) —
  // one line — when the file is not a readable bag, a topic the replay needs is missing, or
  // the recording disagrees with `geometry` (image size, camera matrix, LRF steps, pivot).
  BagHead(const std::string& path, const geometry::HeadGeometry& geometry,
          const UrgParameters& urg = {});
  ~BagHead() override;

  const geometry::HeadGeometry& geometry() const override;
  const UrgParameters& urg() const override;
  head::Duration now() const override;
  void wait(head::Duration duration) override;
  geometry::MotorAngles angles() const override;
  std::optional<head::Duration> move_to(const geometry::MotorAngles& target) override;
  head::StereoFrame grab_stereo() override;
  lrf::RawScanLine scan() override;

  // What the recording holds.
  int frame_count() const;
  int line_count() const;
  int sweep_count() const;          // clouds recorded (whole sweeps)
  int sweep_lines() const;          // lines of the first recorded sweep
  head::Duration duration() const;  // from the first message to the last
  double origin_stamp_s() const;    // the ROS stamp of head time 0 (the first message)
  int commands_ignored() const;     // move_to calls: recorded data does not move

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace osr::ros
