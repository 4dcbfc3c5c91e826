#pragma once
// The whole head: motors, LRF, and the two cameras mounted on the LRF (chapter Eq. 1–10).
// Maps a point between Σr, Σl, Σcl, Σcr and the two images for given motor angles.

#include <string>

#include "osr/geometry/head_kinematics.hpp"
#include "osr/geometry/pinhole_camera.hpp"
#include "osr/geometry/stereo_rig.hpp"
#include "osr/geometry/transform.hpp"

namespace osr::geometry {

// The chapter's design (§2.2): optical axes parallel to the LRF's scan plane, R^l_c = the
// body→optical rotation, p^l_cl = −p^l_cr with the left camera at +y. `baseline` in metres.
Transform chapter_lrf_from_left_camera(double baseline);
Transform chapter_lrf_from_right_camera(double baseline);

struct HeadGeometry {
  HeadKinematics kinematics;
  Transform lrf_from_left_camera = chapter_lrf_from_left_camera(0.12);    // H^l_cl (Eq. 6)
  Transform lrf_from_right_camera = chapter_lrf_from_right_camera(0.12);  // H^l_cr (Eq. 6)
  CameraIntrinsics left_intrinsics;
  CameraIntrinsics right_intrinsics;

  // H^r_cl = H^r_l H^l_cl (Eq. 7), and the same for the right camera.
  Transform robot_from_left_camera(const MotorAngles& angles) const;
  Transform robot_from_right_camera(const MotorAngles& angles) const;
  StereoRig stereo_rig() const;
  std::string validate() const;
};

// One point seen from every frame of the head.
struct HeadPoint {
  Eigen::Vector3d robot;         // Σr, metres
  Eigen::Vector3d lrf;           // Σl
  Eigen::Vector3d left_camera;   // Σcl (optical)
  Eigen::Vector3d right_camera;  // Σcr
  Projection left;               // pixel in the left image, or why none (Eq. 8–10)
  Projection right;
};

// Throw osr::InvalidOptions when head.validate() names a problem.
HeadPoint locate_lrf_point(const HeadGeometry& head, const MotorAngles& angles,
                           const Eigen::Vector3d& p_lrf);
HeadPoint locate_robot_point(const HeadGeometry& head, const MotorAngles& angles,
                             const Eigen::Vector3d& p_robot);

}  // namespace osr::geometry
