#pragma once
// Pedestrians who walk around the robot as people do: someone whose path the robot blocks
// steps aside early, slows while the sidestep is not yet wide enough, waits rather than walk
// into it, and drifts back onto the path once past. The walk is stepped at fixed times
// (kAvoidanceStepS apart from t = 0), so it depends only on where the obstacle stood at those
// times, not on how often the scene is posed. Contacts — a pedestrian's body overlapping the
// obstacle's circle — are recorded whether the obstacle moves or not.

#include "osr/sim/scene.hpp"

namespace osr::sim {

inline constexpr double kAvoidanceStepS = 0.05;         // s
inline constexpr double kPedestrianBodyRadiusM = 0.25;  // shoulders and swinging arms
// The gap people keep from the obstacle's edge to their body when passing it (m).
inline constexpr double kPassingGapM = 0.35;
inline constexpr double kLookAheadM = 3.0;  // they react this far ahead along their path
inline constexpr double kSidestepSpeedM_S = 0.5;
inline constexpr double kReturnSpeedM_S = 0.3;  // back onto the path once past

// Centre distance below which a pedestrian's body touches `obstacle`.
double contact_distance(const Obstacle& obstacle);
// Centre distance a passing pedestrian keeps from `obstacle`.
double passing_distance(const Obstacle& obstacle);

// Walks scene.pedestrians from scene.walked_to_s to t_s around *scene.obstacle (which must be
// set), appending to scene.contacts. A t_s before walked_to_s changes nothing.
void walk_around_obstacle(Scene& scene, double t_s);

}  // namespace osr::sim
