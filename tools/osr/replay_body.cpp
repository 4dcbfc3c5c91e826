#include "replay_body.hpp"

#include <cstdio>

namespace osr::tools {

void ReplayBody::refuse(const std::string& what) {
  char line[200];
  std::snprintf(line, sizeof line, "t=%.2f s %s: refused (%s)", head::to_seconds(clock_.now()),
                what.c_str(), why_.c_str());
  refusals_.push_back(line);
}

robot::Duration ReplayBody::drive(double v, double omega, robot::Duration duration) {
  char what[96];
  std::snprintf(what, sizeof what, "drive v=%.2f m/s omega=%.2f rad/s", v, omega);
  refuse(what);
  clock_.wait(duration);
  return duration;
}

std::optional<robot::Duration> ReplayBody::move_arm(robot::Side side, const robot::ArmJoints&) {
  refuse(std::string("move the ") + robot::to_string(side) + " arm");
  return std::nullopt;
}

robot::Duration ReplayBody::set_hand_opening(robot::Side side, double opening_m) {
  char what[96];
  std::snprintf(what, sizeof what, "open the %s hand to %.3f m", robot::to_string(side), opening_m);
  refuse(what);
  return robot::Duration(0);
}

robot::Duration ReplayBody::release_into_bin(robot::Side side, robot::Bin bin) {
  refuse(std::string("release the ") + robot::to_string(side) + " hand into " +
         robot::to_string(bin));
  return robot::Duration(0);
}

}  // namespace osr::tools
