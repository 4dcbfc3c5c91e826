#include "osr/geometry/distortion.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace osr::geometry {

bool RadialTangential::is_zero() const {
  return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0;
}

Eigen::Vector2d RadialTangential::distort(const Eigen::Vector2d& ideal) const {
  const double x = ideal.x(), y = ideal.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

std::optional<Eigen::Vector2d> RadialTangential::undistort(const Eigen::Vector2d& distorted) const {
  if (is_zero()) return distorted;
  constexpr int kMaxIterations = 50;
  constexpr double kTolerance = 1e-14;
  Eigen::Vector2d p = distorted;
  for (int i = 0; i < kMaxIterations; ++i) {
    const double x = p.x(), y = p.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dradial = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);  // d radial / d r²
    Eigen::Matrix2d jacobian;
    jacobian(0, 0) = radial + 2.0 * x * x * dradial + 2.0 * p1 * y + 6.0 * p2 * x;
    jacobian(0, 1) = 2.0 * x * y * dradial + 2.0 * p1 * x + 2.0 * p2 * y;
    jacobian(1, 0) = 2.0 * x * y * dradial + 2.0 * p1 * x + 2.0 * p2 * y;
    jacobian(1, 1) = radial + 2.0 * y * y * dradial + 6.0 * p1 * y + 2.0 * p2 * x;
    const Eigen::Vector2d residual = distort(p) - distorted;
    if (residual.squaredNorm() < kTolerance * kTolerance) return p;
    if (std::abs(jacobian.determinant()) < 1e-12) return std::nullopt;
    p -= jacobian.inverse() * residual;
    if (!p.allFinite()) return std::nullopt;
  }
  if ((distort(p) - distorted).norm() < 1e-9) return p;
  return std::nullopt;
}

double RadialTangential::max_monotonic_radius() const {
  // d/dr [r(1 + k1 r² + k2 r⁴ + k3 r⁶)] = 1 + 3k1 r² + 5k2 r⁴ + 7k3 r⁶.
  constexpr double kSearchLimit = 10.0;
  constexpr double kStep = 1e-3;
  for (double r = 0.0; r <= kSearchLimit; r += kStep) {
    const double r2 = r * r;
    if (1.0 + r2 * (3.0 * k1 + r2 * (5.0 * k2 + r2 * 7.0 * k3)) <= 0.0) return r;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace osr::geometry
