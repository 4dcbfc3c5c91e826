#pragma once
// Radial-tangential lens distortion (OpenCV's "plumb_bob" model, k1 k2 p1 p2 k3), acting on
// normalised image coordinates (x/z, y/z). The chapter assumes none; real lenses need it.

#include <Eigen/Core>
#include <optional>
#include <string>

namespace osr::geometry {

struct RadialTangential {
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;

  bool is_zero() const;
  // Ideal normalised point → distorted normalised point.
  Eigen::Vector2d distort(const Eigen::Vector2d& ideal) const;
  // Distorted → ideal, by Newton iteration on the model's Jacobian; nullopt when it does
  // not converge (a point beyond the fold of the model).
  std::optional<Eigen::Vector2d> undistort(const Eigen::Vector2d& distorted) const;
  // Largest radius r = |ideal| up to which the radial part r·(1 + k1 r² + k2 r⁴ + k3 r⁶)
  // still grows; beyond it the model folds back and points would land at wrong pixels.
  // Infinity when it never folds. Searched up to r = 10.
  double max_monotonic_radius() const;
};

}  // namespace osr::geometry
