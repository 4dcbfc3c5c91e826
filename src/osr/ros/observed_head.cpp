#include "osr/ros/observed_head.hpp"

namespace osr::ros {

std::optional<head::Duration> ObservedHead::move_to(const geometry::MotorAngles& target) {
  std::optional<head::Duration> took = inner_.move_to(target);
  if (took) observer_.on_angles(inner_.angles(), inner_.now());
  return took;
}

head::StereoFrame ObservedHead::grab_stereo() {
  head::StereoFrame frame = inner_.grab_stereo();
  observer_.on_frame(frame);
  return frame;
}

lrf::RawScanLine ObservedHead::scan() {
  lrf::RawScanLine line = inner_.scan();
  observer_.on_scan(line);
  return line;
}

}  // namespace osr::ros
