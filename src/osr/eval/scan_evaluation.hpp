#pragma once
// Scoring a scan measurement against the truth of a scene (`osr eval scan`): floor inliers
// against the floor labels, the floor's normal against the true one, and each true object
// (bottle, can) against the nearest measured object. The truth comes from the geometric
// synthetic scenes (scan_truth below) or from the simulator (app/scan_eval.hpp); cloud knows
// nothing of the simulator.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/sim/litter_catalog.hpp"
#include "osr/synthetic/synthetic_scene.hpp"

namespace osr::eval {

// One true object of a scene: a cylinder-like litter object.
struct TrueObject {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // Σr, m: the middle of its axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // Σr, unit
  double radius = 0.0;                               // m
  double length = 0.0;                               // m
  bool standing = false;
  std::uint32_t label = kLabelObjectBase;  // the grid label of its points
  sim::LitterClass cls = sim::LitterClass::kBottle;
};

struct ScanTruth {
  bool has_floor = true;
  Eigen::Vector3d floor_normal = Eigen::Vector3d::UnitZ();  // Σr, unit; n·x = offset
  double floor_offset = 0.0;                                // m
  std::vector<TrueObject> objects;
};

// The truth of a synthetic scene: planes[0] is the floor, cylinder k has label 100 + k.
ScanTruth scan_truth(const synthetic::SyntheticScene& scene);

struct ScoreOptions {
  // m: a measured object within this of a true centre is that object (nearest first).
  double match_distance = 0.1;
  // An object "should be detected" when it lies in the LRF's useful range (horizontal distance
  // from Σr's origin in [min_distance, max_distance]) and the scan has at least min_points of
  // its points. Other objects are not scored, and measured objects matched to them are not
  // counted as unmatched.
  double min_distance = 0.5;  // m
  double max_distance = 2.0;  // m
  int min_points = 30;        // visible points (grid labels)
};

struct BottleScore {
  sim::LitterClass cls = sim::LitterClass::kBottle;
  bool scored = false;  // should be detected (ScoreOptions)
  bool detected = false;
  bool truly_standing = false;
  bool pose_correct = false;                                // lying/standing classified right
  std::size_t points = 0;                                   // its points in the grid (labels)
  double distance = 0.0;                                    // m, horizontal, from the robot origin
  double center_error = 0.0;                                // m
  Eigen::Vector3d center_offset = Eigen::Vector3d::Zero();  // Σr, m: measured − true centre
  double axis_error_deg = 0.0;                              // deg, unoriented
  double yaw_error_deg = 0.0;  // deg, mod 180°; lying objects classified lying only
};

struct SceneScore {
  std::size_t floor_true_positive = 0;  // found-floor inliers labelled floor
  std::size_t floor_inliers = 0;        // found-floor inliers
  std::size_t floor_truth = 0;          // valid points labelled floor
  bool floor_found = false;
  double floor_angle_error_deg = 0.0;  // when found
  std::vector<BottleScore> bottles;    // one per true object, scored or not
  std::size_t unmatched_objects = 0;   // measured objects no true object claimed
};

// Each measured object is claimed once: the true objects take their nearest free measured
// object within match_distance, the closest pairs first.
SceneScore score_scan(const ScanTruth& truth, const PointGrid& grid,
                      const cloud::ScanMeasurement& measurement, const ScoreOptions& options = {});

// The synthetic scene's truth, every cylinder scored (ScoreOptions with no range or point
// limits), as `osr eval scan --source synthetic` did before the simulator source existed.
SceneScore score_scan(const synthetic::SyntheticScene& scene, const PointGrid& grid,
                      const cloud::ScanMeasurement& measurement, double match_distance = 0.1);

}  // namespace osr::eval
