#pragma once
// Scoring a scan measurement against the truth of a synthetic scene (`osr eval scan`):
// floor inliers against the floor labels, the floor's normal against the true one, and each
// true bottle against the nearest measured object.

#include <cstddef>
#include <vector>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/cloud/synthetic_scene.hpp"

namespace osr::cloud {

struct BottleScore {
  bool detected = false;
  bool truly_standing = false;
  bool pose_correct = false;    // lying/standing classified right
  double distance = 0.0;        // m, horizontal, from the robot origin
  double center_error = 0.0;    // m
  double axis_error_deg = 0.0;  // deg, unoriented
  double yaw_error_deg = 0.0;   // deg, mod 180°; lying bottles only
};

struct SceneScore {
  std::size_t floor_true_positive = 0;  // found-floor inliers labelled floor
  std::size_t floor_inliers = 0;        // found-floor inliers
  std::size_t floor_truth = 0;          // valid points labelled floor
  bool floor_found = false;
  double floor_angle_error_deg = 0.0;  // when found
  std::vector<BottleScore> bottles;    // one per true cylinder
  std::size_t unmatched_objects = 0;   // measured objects no bottle claimed
};

// A bottle is detected when a measured object's centre lies within `match_distance` of its
// true centre (each object claimed once, nearest first).
SceneScore score_scan(const SyntheticScene& scene, const PointGrid& grid,
                      const ScanMeasurement& measurement, double match_distance = 0.1);

}  // namespace osr::cloud
