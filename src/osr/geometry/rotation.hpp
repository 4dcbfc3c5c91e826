#pragma once
// Elementary rotations and the head's Z-Y-X rotation (chapter Eq. 2–3).

#include <Eigen/Core>

namespace osr::geometry {

// Rotation by gamma (rad) about x: the head's roll.
Eigen::Matrix3d rotation_x(double gamma);
// Rotation by beta (rad) about y: the head's tilt; positive tips x (forward) down.
Eigen::Matrix3d rotation_y(double beta);
// Rotation by alpha (rad) about z: the head's pan; positive turns x toward y (left).
Eigen::Matrix3d rotation_z(double alpha);
// R^r_l = R_Z(alpha) R_Y(beta) R_X(gamma) (Eq. 2).
Eigen::Matrix3d rotation_zyx(double alpha, double beta, double gamma);

// The fixed rotation from a camera's optical frame (z forward, x right, y down) to a body
// frame (x forward, y left, z up): the columns are the optical axes seen in the body frame.
// It is the chapter's R^l_c "≈ I" in our conventions (ALGORITHMS.md §1.1).
Eigen::Matrix3d body_from_optical();

}  // namespace osr::geometry
