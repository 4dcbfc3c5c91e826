#pragma once
// Homogeneous transforms (chapter Eq. 1, 4, 5, 7). A transform named `a_from_b` maps
// coordinates in frame b into frame a: the chapter's H^a_b.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace osr::geometry {

// A rigid transform [R p; 0 1]. Eigen's Isometry3d composes with `*` (a_from_b * b_from_c
// = a_from_c) and inverts exactly as Eq. 5; these helpers name the chapter's equations.
using Transform = Eigen::Isometry3d;

// H = [R p; 0 1] (Eq. 1). `rotation` must be orthonormal with determinant +1 (OSR_CHECK:
// osr::ContractViolation otherwise).
Transform make_transform(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

// H⁻¹ = [Rᵀ, −Rᵀp; 0 1] (Eq. 5), written out rather than as a general 4×4 inverse.
Transform inverse(const Transform& a_from_b);

// x^a = H^a_b x^b for a point (Eq. 4).
Eigen::Vector3d transform_point(const Transform& a_from_b, const Eigen::Vector3d& p_b);

// True when the rotation part is orthonormal with det +1 to `tolerance`.
bool is_rigid(const Eigen::Matrix3d& rotation, double tolerance = 1e-9);

}  // namespace osr::geometry
