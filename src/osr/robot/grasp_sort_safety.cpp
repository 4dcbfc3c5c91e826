#include "osr/robot/grasp_sort_safety.hpp"

#include <algorithm>
#include <cmath>

namespace osr::robot {

bool grasp_confirmed(const RobotConfig& config, double strain_gauge_n) {
  return strain_gauge_n > config.grip_force_threshold_n;
}

Bin sort_bin(bool magnetic) { return magnetic ? Bin::kSteelCans : Bin::kOther; }

std::optional<double> nearest_return(const SafetyScan& scan) {
  std::optional<double> nearest;
  for (double r : scan.range_m)
    if (std::isfinite(r) && r >= 0 && (!nearest || r < *nearest)) nearest = r;
  return nearest;
}

bool people_within(const SafetyScan& scan, double distance_m) {
  const std::optional<double> nearest = nearest_return(scan);
  return nearest && *nearest < distance_m;
}

bool safety_stop(const RobotConfig& config, const SafetyScan& scan) {
  return people_within(scan, config.safety_distance_m);
}

}  // namespace osr::robot
