#include "osr/geometry/transform.hpp"

#include <cmath>

#include "osr/core/error.hpp"

namespace osr::geometry {

Transform make_transform(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  OSR_CHECK(is_rigid(rotation, 1e-6), "make_transform: the rotation must be orthonormal, det +1");
  Transform h = Transform::Identity();
  h.linear() = rotation;
  h.translation() = translation;
  return h;
}

Transform inverse(const Transform& a_from_b) {
  const Eigen::Matrix3d rt = a_from_b.linear().transpose();
  return make_transform(rt, -rt * a_from_b.translation());
}

Eigen::Vector3d transform_point(const Transform& a_from_b, const Eigen::Vector3d& p_b) {
  return a_from_b.linear() * p_b + a_from_b.translation();
}

bool is_rigid(const Eigen::Matrix3d& rotation, double tolerance) {
  const bool orthonormal =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <=
      tolerance;
  return orthonormal && std::abs(rotation.determinant() - 1.0) <= tolerance;
}

}  // namespace osr::geometry
