#pragma once
// The two head cameras as a stereo pair: baseline and triangulation of a matched pixel pair.

#include <optional>

#include "osr/geometry/pinhole_camera.hpp"
#include "osr/geometry/transform.hpp"

namespace osr::geometry {

struct Triangulation {
  Eigen::Vector3d p_lrf;  // the point in Σl, metres: midpoint of the rays' closest approach
  double ray_gap = 0.0;   // metres: distance between the two rays there (0 for a perfect pair)
};

class StereoRig {
 public:
  StereoRig(const CameraIntrinsics& left, const CameraIntrinsics& right,
            const Transform& lrf_from_left, const Transform& lrf_from_right);

  const PinholeCamera& left() const { return left_; }
  const PinholeCamera& right() const { return right_; }
  const Transform& lrf_from_left() const { return lrf_from_left_; }
  const Transform& lrf_from_right() const { return lrf_from_right_; }

  // Distance between the two optical centres, metres.
  double baseline() const;
  // Triangulates a pixel in the left image with its match in the right image. nullopt when a
  // pixel cannot be back-projected, the rays are (near) parallel, or the point is not in front
  // of both cameras.
  std::optional<Triangulation> triangulate(const Eigen::Vector2d& pixel_left,
                                           const Eigen::Vector2d& pixel_right) const;

 private:
  PinholeCamera left_;
  PinholeCamera right_;
  Transform lrf_from_left_;
  Transform lrf_from_right_;
};

}  // namespace osr::geometry
