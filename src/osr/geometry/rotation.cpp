#include "osr/geometry/rotation.hpp"

#include <cmath>

namespace osr::geometry {

Eigen::Matrix3d rotation_x(double gamma) {
  const double c = std::cos(gamma), s = std::sin(gamma);
  Eigen::Matrix3d r;
  r << 1, 0, 0,  //
      0, c, -s,  //
      0, s, c;
  return r;
}

Eigen::Matrix3d rotation_y(double beta) {
  const double c = std::cos(beta), s = std::sin(beta);
  Eigen::Matrix3d r;
  r << c, 0, s,  //
      0, 1, 0,   //
      -s, 0, c;
  return r;
}

Eigen::Matrix3d rotation_z(double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  Eigen::Matrix3d r;
  r << c, -s, 0,  //
      s, c, 0,    //
      0, 0, 1;
  return r;
}

Eigen::Matrix3d rotation_zyx(double alpha, double beta, double gamma) {
  return rotation_z(alpha) * rotation_y(beta) * rotation_x(gamma);
}

Eigen::Matrix3d body_from_optical() {
  Eigen::Matrix3d r;
  // columns: optical x (right) = body -y, optical y (down) = body -z, optical z = body x.
  r << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return r;
}

}  // namespace osr::geometry
