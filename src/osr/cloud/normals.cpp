#include "osr/cloud/normals.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "osr/core/error.hpp"

namespace osr::cloud {

std::string NormalOptions::validate() const {
  if (stride < 1) return "stride must be >= 1";
  if (max_stride < stride) return "max_stride must be >= stride";
  if (!(min_span >= 0.0) || !(max_span > min_span)) return "need 0 <= min_span < max_span";
  if (!(span_per_metre >= 0.0 && span_per_metre <= 1.0)) return "span_per_metre must be in [0, 1]";
  if (!(min_sin_angle > 0.0 && min_sin_angle < 1.0)) return "min_sin_angle must lie in (0, 1)";
  return {};
}

namespace {

bool finite(const Eigen::Vector3f& y) {
  return std::isfinite(y.x()) && std::isfinite(y.y()) && std::isfinite(y.z());
}

// The difference to the nearest valid neighbour x[s·pitch] at a stride s in [stride,
// min(max_stride, room)] (room: grid steps left in that direction) whose span reaches
// min_span; 0 when there is none, or a span exceeds max_span (a depth jump). `hint` is the
// stride found for the previous point of the row: the search starts there and steps down
// while the span still reaches min_span, so the cost stays O(1) per point however dense the
// grid (spans grow monotonically with s on a surface). Returns the stride and sets `out` and
// its squared length `out2`.
int neighbour_span(const Eigen::Vector3f* x, std::ptrdiff_t pitch, int room, float min_span2,
                   float max_span2, int hint, const NormalOptions& o, Eigen::Vector3f& out,
                   float& out2) {
  const int last = std::min(o.max_stride, room);
  if (last < o.stride) return 0;  // off the grid
  const Eigen::Vector3f x0 = *x;
  auto span2 = [&](int s, Eigen::Vector3f& d) {
    const Eigen::Vector3f& y = x[s * pitch];
    if (!finite(y)) return -1.0f;  // a hole
    d = y - x0;
    return d.squaredNorm();
  };
  int start = std::clamp(hint, o.stride, last);
  Eigen::Vector3f d;
  while (start > o.stride) {
    if (span2(start - 1, d) < min_span2) break;  // too short, or a hole
    --start;
  }
  for (int s = start; s <= last; ++s) {
    const float len2 = span2(s, d);
    if (len2 < 0) continue;  // a hole: try the next stride
    if (len2 > max_span2) return 0;
    if (len2 >= min_span2) {
      out = d;
      out2 = len2;
      return s;
    }
  }
  return 0;
}

// The normal at (i, j) by Eq. 19–21, or false; `hint_i`, `hint_j` carry the strides found
// for the previous point of the row.
bool normal_at(const PointGrid& grid, int i, int j, const NormalOptions& o, float min_span2,
               float max_span2, int& hint_i, int& hint_j, Eigen::Vector3f& out) {
  const Eigen::Vector3f* x = grid.points.data() + grid.index(i, j);
  if (!finite(*x)) return false;
  if (o.span_per_metre > 0) {
    // Grows with range, but stays clear of max_span (a span beyond it is a depth jump).
    const float s = std::min(static_cast<float>(o.span_per_metre) * x->norm(),
                             0.8f * static_cast<float>(o.max_span));
    min_span2 = std::max(min_span2, s * s);
  }
  Eigen::Vector3f l, m;
  float l2 = 0, m2 = 0;
  const int si = neighbour_span(x, 1, grid.width - 1 - i, min_span2, max_span2, hint_i, o, l, l2);
  if (si == 0) return false;
  hint_i = si;
  const int sj =
      neighbour_span(x, grid.width, grid.height - 1 - j, min_span2, max_span2, hint_j, o, m, m2);
  if (sj == 0) return false;
  hint_j = sj;
  Eigen::Vector3f n = l.cross(m);  // Eq. 21
  const float n2 = n.squaredNorm();
  const float min_sin = static_cast<float>(o.min_sin_angle);
  if (!(n2 > min_sin * min_sin * l2 * m2)) return false;  // |n| = |l||m| sin ∠(l, m)
  n /= std::sqrt(n2);
  if (n.x() < 0) n = -n;
  out = n;
  return true;
}

}  // namespace

std::vector<Eigen::Vector3f> compute_normals(const PointGrid& grid, const NormalOptions& o) {
  require_valid(o, "compute_normals");
  std::vector<Eigen::Vector3f> normals(grid.size(), PointGrid::hole());
  const float min_span2 = static_cast<float>(o.min_span * o.min_span);
  const float max_span2 = static_cast<float>(o.max_span * o.max_span);
  for (int j = 0; j < grid.height; ++j) {
    int hint_i = o.stride, hint_j = o.stride;
    for (int i = 0; i < grid.width; ++i) {
      normal_at(grid, i, j, o, min_span2, max_span2, hint_i, hint_j, normals[grid.index(i, j)]);
    }
  }
  return normals;
}

SampledNormals compute_normals_sampled(const PointGrid& grid, const NormalOptions& o, int step) {
  require_valid(o, "compute_normals_sampled");
  SampledNormals out;
  out.step = std::max(1, step);
  out.points_per_normal = grid.height > 1 ? static_cast<double>(out.step) * out.step : out.step;
  const int s = out.step;
  const std::size_t expected =
      static_cast<std::size_t>((grid.width + s - 1) / s) * ((grid.height + s - 1) / s);
  out.index.reserve(expected);
  out.normal.reserve(expected);
  const float min_span2 = static_cast<float>(o.min_span * o.min_span);
  const float max_span2 = static_cast<float>(o.max_span * o.max_span);
  Eigen::Vector3f n;
  for (int j = 0; j < grid.height; j += s) {
    int hint_i = o.stride, hint_j = o.stride;
    for (int i = 0; i < grid.width; i += s) {
      if (normal_at(grid, i, j, o, min_span2, max_span2, hint_i, hint_j, n)) {
        out.index.push_back(static_cast<std::uint32_t>(grid.index(i, j)));
        out.normal.push_back(n);
      }
    }
  }
  return out;
}

SampledNormals sample_normals(const PointGrid& grid, const std::vector<Eigen::Vector3f>& normals,
                              int step) {
  SampledNormals out;
  OSR_CHECK(normals.size() == grid.size(), "sample_normals: one normal per grid point");
  out.step = std::max(1, step);
  out.points_per_normal = grid.height > 1 ? static_cast<double>(out.step) * out.step : out.step;
  for (int j = 0; j < grid.height; j += out.step) {
    for (int i = 0; i < grid.width; i += out.step) {
      const std::size_t k = grid.index(i, j);
      if (!normals[k].allFinite()) continue;
      out.index.push_back(static_cast<std::uint32_t>(k));
      out.normal.push_back(normals[k]);
    }
  }
  return out;
}

int lattice_step(const PointGrid& grid, int stride, int max_points) {
  if (stride > 0) return stride;
  const long long cap = std::max(1, max_points);
  int s = 1;
  while (static_cast<long long>((grid.width + s - 1) / s) * ((grid.height + s - 1) / s) > cap) ++s;
  return s;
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
