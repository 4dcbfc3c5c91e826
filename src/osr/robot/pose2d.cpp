#include "osr/robot/pose2d.hpp"

#include <cmath>
#include <numbers>

namespace osr::robot {

Eigen::Vector2d to_outer(const Pose2d& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y()};
}

Eigen::Vector2d to_robot(const Pose2d& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double dx = p.x() - pose.x, dy = p.y() - pose.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

Eigen::Vector2d carry_target(const Pose2d& from, const Pose2d& to, const Eigen::Vector2d& p) {
  return to_robot(to, to_outer(from, p));
}

Pose2d compose(const Pose2d& a, const Pose2d& b) {
  const Eigen::Vector2d p = to_outer(a, {b.x, b.y});
  return {p.x(), p.y(), wrap_angle(a.theta + b.theta)};
}

double wrap_angle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  a = std::remainder(a, kTwoPi);  // [−π, π]
  return a <= -std::numbers::pi ? a + kTwoPi : a;
}

}  // namespace osr::robot
