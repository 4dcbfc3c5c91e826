#pragma once
// Where a tracked pixel lies on the street, where to point the head at a point, and the robot's
// odometry frame: the little geometry the pipeline does between the methods.

#include <Eigen/Core>
#include <optional>

#include "osr/geometry/head_geometry.hpp"
#include "osr/robot/robot_body.hpp"

namespace osr::pipeline {

// The point of the left camera's ray through `pixel` at height `height_m` above the floor
// (Σr, z = 0 the floor); nullopt when the ray does not come down to it in front.
std::optional<Eigen::Vector3d> ground_point(const geometry::HeadGeometry& head,
                                            const geometry::MotorAngles& angles,
                                            const Eigen::Vector2d& pixel, double height_m);

// Pan and tilt (roll kept) that bring `p_robot` to the left image's centre, clamped to the
// motors' limits.
geometry::MotorAngles look_at(const geometry::HeadGeometry& head, const geometry::MotorAngles& from,
                              const Eigen::Vector3d& p_robot);

// The LRF's pan and tilt that put its scan plane through `p_robot` (the LRF turns about the
// pivot).
geometry::MotorAngles lrf_aim(const geometry::HeadGeometry& head, const Eigen::Vector3d& p_robot);

// A point of Σr (x, y) in the odometry frame of `pose`, and back.
Eigen::Vector2d odom_from_robot(const robot::Pose2d& pose, const Eigen::Vector2d& p_robot);
Eigen::Vector2d robot_from_odom(const robot::Pose2d& pose, const Eigen::Vector2d& p_odom);

}  // namespace osr::pipeline
