#pragma once
// Test-support code, also used by `osr eval scan` and `osr bench scan`: a geometric model of a
// URG-04LX tilt scan for evaluation, not a simulator. Rays of the URG's beam geometry
// (UrgParameters), tilted by
// geometry::HeadKinematics, are cast against infinite planes (floor, walls), finite
// cylinders with end caps (bottles) and spheres (clutter); ranges get the URG's noise
// (±10 mm below 1 m, ±1 % beyond, read as 2σ), are quantised to 1 mm, and beams at depth
// edges drop out at random. Every point carries its truth label (PointGrid labels).

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"
#include "osr/core/urg_parameters.hpp"
#include "osr/geometry/head_kinematics.hpp"

namespace osr::synthetic {

struct SyntheticPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // Σr, unit
  double offset = 0.0;                                // m: n·x = offset
  std::uint32_t label = kLabelFloor;
};

struct SyntheticCylinder {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // Σr, m: middle of the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();   // Σr, unit
  double radius = 0.033;                             // m
  double length = 0.2;                               // m
};

struct SyntheticSphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // Σr, m
  double radius = 0.1;                               // m
};

// Cylinder k has label kLabelObjectBase + k; spheres kLabelClutter.
struct SyntheticScene {
  std::vector<SyntheticPlane> planes;
  std::vector<SyntheticCylinder> cylinders;
  std::vector<SyntheticSphere> spheres;
};

struct SyntheticScanOptions {
  geometry::HeadKinematics kinematics;  // Σr ← Σl for each tilt
  UrgParameters urg;                    // beam geometry (AFRT, ARES)
  int half_width_steps = 242;           // beams AFRT ± this (the chapter's 170°)
  double pan = 0.0;                     // α, rad
  double tilt_min = 0.0;                // β of the first row, rad (positive = nose down)
  double tilt_max = 45.0 * M_PI / 180;  // β of the last row, rad
  double tilt_step = 0.5 * M_PI / 180;  // Δβ, rad (§5.4: 0.5°–1°)
  double min_range = 0.02;              // m: DMIN
  double max_range = 4.0;               // m: beyond, no return
  double accuracy_near = 0.010;         // m: ± accuracy up to 1 m
  double accuracy_far_fraction = 0.01;  // ± fraction of the range beyond 1 m
  double sigma_per_accuracy = 0.5;      // σ = this × accuracy (± read as 2σ)
  double edge_jump = 0.05;              // m: range jump to a neighbour beam that marks an edge
  double edge_dropout = 0.5;            // probability that an edge beam has no return
  double random_dropout = 0.005;        // probability that any beam has no return
  std::string validate() const;
};

// Width = 2·half_width_steps + 1 beams, height = tilt rows. Seeded: same rng state, same grid.
PointGrid render_synthetic_scan(const SyntheticScene& scene, const SyntheticScanOptions& options,
                                std::mt19937_64& rng);

// The valid points of a grid in a seeded shuffled order as one row (height 1), labels kept:
// the same scan as a cloud without a grid.
PointGrid shuffled_row(const PointGrid& grid, std::uint64_t seed);

// A random street-like scene for evaluation: a floor (tilted up to `max_floor_tilt`), with
// probability 1/2 a wall 2–3 m ahead, and 1–3 bottles (r 30–45 mm, L 150–300 mm, lying with
// probability 0.7 else standing, any yaw) at 0.5–2 m, within ±35° of straight ahead, apart.
struct RandomSceneOptions {
  double max_floor_tilt = 3.0 * M_PI / 180;  // rad
  double min_distance = 0.5;                 // m, horizontal from the robot origin
  double max_distance = 2.0;                 // m
  int min_bottles = 1;
  int max_bottles = 3;
};
SyntheticScene random_scene(const RandomSceneOptions& options, std::mt19937_64& rng);

// A lying bottle on a floor n·x = offset: axis along `yaw` in the floor (as
// BottlePosture::yaw), centre at height r above the floor point nearest `foot`.
SyntheticCylinder lying_bottle(const SyntheticPlane& floor, const Eigen::Vector3d& foot, double yaw,
                               double radius, double length);
// A standing bottle on that floor.
SyntheticCylinder standing_bottle(const SyntheticPlane& floor, const Eigen::Vector3d& foot,
                                  double radius, double length);

}  // namespace osr::synthetic
