#pragma once
// The three small decisions of ALGORITHMS.md §10.3 steps 6–7 and the people rule: is something
// held (strain gauge), which bin (magnetic sensor), must the robot stop (safety scan).

#include <optional>
#include <vector>

#include "osr/robot/robot_config.hpp"

namespace osr::robot {

// One sweep of the safety scanners, in Σr on their horizontal plane (RobotConfig's height):
// bearing (Σr) and range of each beam from its scanner, NaN where nothing returned.
struct SafetyScan {
  std::vector<double> bearing_rad;
  std::vector<double> range_m;
  // Each beam's scanner position, Σr; empty: every beam from the front scanner.
  std::vector<Eigen::Vector2d> origin_in_robot;
};

// The strain gauge confirms a grasp above RobotConfig::grip_force_threshold_n.
bool grasp_confirmed(const RobotConfig& config, double strain_gauge_n);

// Magnetic sensor fires → steel can bin; otherwise the other bin.
Bin sort_bin(bool magnetic);

// The nearest return of the scan (m), nullopt when nothing returned.
std::optional<double> nearest_return(const SafetyScan& scan);
// Anything closer than `distance_m` to the scanner: stop drive and arms.
bool people_within(const SafetyScan& scan, double distance_m);
// The same with RobotConfig::safety_distance_m.
bool safety_stop(const RobotConfig& config, const SafetyScan& scan);

}  // namespace osr::robot
