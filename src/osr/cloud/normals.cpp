#include "osr/cloud/normals.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace osr::cloud {

std::string NormalOptions::validate() const {
  if (stride < 1) return "stride must be >= 1";
  if (max_stride < stride) return "max_stride must be >= stride";
  if (!(min_span >= 0.0) || !(max_span > min_span)) return "need 0 <= min_span < max_span";
  if (!(min_sin_angle > 0.0 && min_sin_angle < 1.0)) return "min_sin_angle must lie in (0, 1)";
  return {};
}

namespace {

// The difference to the nearest valid neighbour at a stride in [stride, max_stride] whose span
// reaches min_span; false when there is none, or a span exceeds max_span (a depth jump).
// `hint` is the stride found for the previous point of the row: the search starts there and
// steps down while the span still reaches min_span, so the cost stays O(1) per point however
// dense the grid (spans grow monotonically with s on a surface). Returns the stride, or 0.
int neighbour_span(const PointGrid& grid, int i, int j, int di, int dj, float min_span2,
                   float max_span2, int hint, const NormalOptions& o, Eigen::Vector3f& out) {
  const Eigen::Vector3f& x = grid.at(i, j);
  auto span2 = [&](int s, Eigen::Vector3f& d) {
    const int ni = i + di * s, nj = j + dj * s;
    if (ni >= grid.width || nj >= grid.height) return -1.0f;  // off the grid
    const Eigen::Vector3f& y = grid.at(ni, nj);
    if (!y.allFinite()) return -2.0f;  // a hole
    d = y - x;
    return d.squaredNorm();
  };
  int start = std::clamp(hint, o.stride, o.max_stride);
  Eigen::Vector3f d;
  while (start > o.stride) {
    const float len2 = span2(start - 1, d);
    if (len2 < min_span2) break;  // too short, a hole, or off the grid
    --start;
  }
  for (int s = start; s <= o.max_stride; ++s) {
    const float len2 = span2(s, d);
    if (len2 == -1.0f) return 0;
    if (len2 == -2.0f) continue;  // a hole: try the next stride
    if (len2 > max_span2) return 0;
    if (len2 >= min_span2) {
      out = d;
      return s;
    }
  }
  return 0;
}

}  // namespace

std::vector<Eigen::Vector3f> compute_normals(const PointGrid& grid, const NormalOptions& o) {
  std::vector<Eigen::Vector3f> normals(grid.size(), PointGrid::hole());
  const float min_span2 = static_cast<float>(o.min_span * o.min_span);
  const float max_span2 = static_cast<float>(o.max_span * o.max_span);
  for (int j = 0; j < grid.height; ++j) {
    int hint_i = o.stride, hint_j = o.stride;
    for (int i = 0; i < grid.width; ++i) {
      if (!grid.valid(i, j)) continue;
      Eigen::Vector3f l, m;
      const int si = neighbour_span(grid, i, j, 1, 0, min_span2, max_span2, hint_i, o, l);
      if (si == 0) continue;
      hint_i = si;
      const int sj = neighbour_span(grid, i, j, 0, 1, min_span2, max_span2, hint_j, o, m);
      if (sj == 0) continue;
      hint_j = sj;
      Eigen::Vector3f n = l.cross(m);  // Eq. 21
      const float norm = n.norm();
      if (!(norm > o.min_sin_angle * l.norm() * m.norm())) continue;
      n /= norm;
      if (n.x() < 0) n = -n;
      normals[grid.index(i, j)] = n;
    }
  }
  return normals;
}

NormalAngles normal_angles(const Eigen::Vector3d& n_in) {
  const Eigen::Vector3d n = n_in.x() < 0 ? Eigen::Vector3d(-n_in) : n_in;
  const double h = std::hypot(n.x(), n.y());
  NormalAngles a;
  // −atan(n^y / n^x), written with atan2 on the canonical half-space so that n^x = 0 gives ±π/2.
  a.theta = h > 0 ? -std::atan2(n.y(), n.x()) : 0.0;
  a.phi = -std::atan2(n.z(), h);
  return a;
}

Eigen::Vector3d normal_from_angles(double theta, double phi) {
  return {std::cos(phi) * std::cos(theta), -std::cos(phi) * std::sin(theta), -std::sin(phi)};
}

double plane_offset(const Eigen::Vector3d& x, double theta, double phi) {
  return (x.x() * std::cos(theta) - x.y() * std::sin(theta)) * std::cos(phi) -
         x.z() * std::sin(phi);
}

}  // namespace osr::cloud
