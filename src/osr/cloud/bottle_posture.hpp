#pragma once
// The 3-D posture of a bottle from its LRF points (chapter §3.2; the method is lost from
// the text, so this follows ALGORITHMS.md §7.6 [INF]). The LRF sees only the near side, so
// the centre comes from a cylinder fit, never from the centroid of the visible points:
// - lying on the floor: axis parallel to the floor at height r, fitted in (yaw, lateral
//   offset, r) by Gauss–Newton on the distance to the cylinder surface;
// - standing: axis along the floor normal, a circle (centre, r) fitted to the points
//   projected on the floor;
// - no floor known: the PCA axis, a circle fitted in the plane across it.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "osr/cloud/plane.hpp"
#include "osr/core/point_grid.hpp"

namespace osr::cloud {

struct BottlePostureOptions {
  // deg: a PCA axis this close to the floor normal means standing (§7.6.2: about 30°).
  double standing_angle_deg = 30.0;
  double min_radius = 0.01;  // m: fitted radius is kept within [min, max]
  double max_radius = 0.08;  // m
  int iterations = 30;       // Gauss–Newton iterations at most
  // The body is fitted alone, without shoulder, neck and cap. m: stretches of this length
  // along the axis are body unless at one end and narrower than the body by more than
  // body_tolerance × r (lying: their top is lower, standing: they lie nearer the axis).
  double profile_bin = 0.02;
  double body_tolerance = 0.3;
  // The URG-04LX's range noise σ, for where a lying bottle's near end face lies: the larger of
  // range_sigma_near (m) and range_sigma_fraction × range (±10 mm below 1 m and ±1 % beyond,
  // read as 2σ).
  double range_sigma_near = 0.005;
  double range_sigma_fraction = 0.005;
  std::string validate() const;
};

struct BottlePosture {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // Σr, m: the middle of the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // Σr, unit; standing: the floor normal
  double length = 0.0;  // m, extent of the points along the axis (standing: top above floor)
  double radius = 0.0;  // m
  bool standing = false;
  // rad, (−π/2, π/2]: the axis' heading in the floor plane, measured from Σr's x axis
  // projected on the floor, counter-clockwise about the floor normal (mod π: the wrist
  // angle of a parallel-jaw hand). NaN when standing.
  double yaw = 0.0;
  std::size_t points = 0;
  double rms = 0.0;  // m, RMS distance of the points from the fitted surface
};

// nullopt for fewer than 6 points or a fit that fails. `floor` may be null.
std::optional<BottlePosture> estimate_bottle_posture(const PointGrid& grid,
                                                     const std::vector<std::size_t>& indices,
                                                     const Plane* floor,
                                                     const Eigen::Vector3d& viewpoint,
                                                     const BottlePostureOptions& options);

// Yaw (rad, (−π/2, π/2]) of a direction in the floor plane, as BottlePosture::yaw.
double yaw_in_floor(const Eigen::Vector3d& direction, const Eigen::Vector3d& floor_normal);

}  // namespace osr::cloud
