#pragma once
// A pose of the robot frame Σr on the ground and the planar transforms the running control
// needs to carry a target from one robot pose to the next (odometry between measurements).

#include <Eigen/Core>

namespace osr::robot {

// The robot frame Σr on the ground, in the odometry frame (the pose where the robot started):
// x forward, y left, theta about z (rad).
struct Pose2d {
  double x = 0.0, y = 0.0, theta = 0.0;
};

// A point given in Σr at `pose` → the frame `pose` is expressed in (odometry or world).
Eigen::Vector2d to_outer(const Pose2d& pose, const Eigen::Vector2d& p_robot);
// A point in the outer frame → Σr at `pose`.
Eigen::Vector2d to_robot(const Pose2d& pose, const Eigen::Vector2d& p_outer);
// A target seen in Σr at pose `from`, as it lies in Σr at pose `to` (both in the same frame).
Eigen::Vector2d carry_target(const Pose2d& from, const Pose2d& to, const Eigen::Vector2d& p);
// `a` followed by the motion `b` given in a's frame.
Pose2d compose(const Pose2d& a, const Pose2d& b);

// An angle wrapped into (−π, π].
double wrap_angle(double a);

}  // namespace osr::robot
