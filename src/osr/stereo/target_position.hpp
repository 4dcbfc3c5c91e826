#pragma once
// The 3-D position of a detected or tracked target from its box in the rectified left image
// (ALGORITHMS.md §8.5), robust to the background inside the box: the floor is fitted to the
// ring of pixels around the box and the box's points on or near it are dropped, then the
// nearest dense depth cluster is kept — the object's pixels, not the box's median. Litter is
// near-cylindrical and stereo sees only its front, so the centre is the visible surface's
// centre pushed back along the line of sight by the mean depth of a cylinder's visible half,
// π/4 of the radius (less as measured, see upright_depth_factor and lying_depth_factor), with the
// radius measured from the points' width across the axis. An upright object's base is on the floor.

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "osr/geometry/transform.hpp"
#include "osr/stereo/rectification.hpp"

namespace osr::stereo {

struct TargetOptions {
  double ring = 0.3;              // ring around the box, as a fraction of its size
  double min_height_m = 0.012;    // points this far above the fitted floor are the object's
  double cluster_depth_m = 0.15;  // kept points lie within this of the densest depth
  int min_points = 30;            // fewer object points: no measurement
  bool cylinder_correction = true;
  // An upright object's push back, × r, in place of π/4: the scanline DP flattens its rows,
  // which cross the curvature, toward the depth of its silhouette (the rows' strongest edges,
  // at the axis' depth), so its visible surface is measured behind the cylinder's mean.
  // Tuned on simulator seeds 10–49 (18 upright targets within 2 m: π/4 pushed 0.36·r too far).
  double upright_depth_factor = 0.43;
  // A lying object's push back, × r, in place of π/4: its rows are flattened too, less than an
  // upright one's. Tuned on seeds 10–49 (108 lying targets within 2 m: π/4 put their centres a
  // median 3.7 mm too far along the line of sight; 0.55–0.72 tried, 0.65–0.68 best).
  double lying_depth_factor = 0.67;
  std::string validate() const;
};

struct TargetMeasurement {
  Eigen::Vector3d centre_left_camera;   // Σcl, m
  Eigen::Vector3d centre_robot;         // Σr, m
  Eigen::Vector3d surface_left_camera;  // Σcl: the visible points' robust centre, uncorrected
  double radius_m = 0;                  // estimated from the points (0 without correction)
  int object_points = 0;                // pixels used
  bool floor_fitted = false;            // false: the floor z = 0 of Σr was assumed
};

// `disparity` CV_32FC1 (rectified left view, 0 = unknown), `box` = [x, y, w, h] in its pixels,
// `robot_from_left_camera` = H^r_cl at the frame's motor angles. nullopt when too few object
// points are found. Throws osr::InvalidOptions on bad options, osr::ContractViolation on a map
// that does not match the geometry.
std::optional<TargetMeasurement> measure_target(const cv::Mat& disparity,
                                                const RectifiedGeometry& geometry,
                                                const geometry::Transform& robot_from_left_camera,
                                                const std::array<double, 4>& box,
                                                const TargetOptions& options = {});

}  // namespace osr::stereo
