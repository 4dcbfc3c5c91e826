#include "osr/cloud/bottle_posture.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace osr::cloud {

std::string BottlePostureOptions::validate() const {
  if (!(standing_angle_deg > 0 && standing_angle_deg < 90)) {
    return "standing_angle_deg must lie in (0, 90)";
  }
  if (!(min_radius > 0 && max_radius > min_radius)) return "need 0 < min_radius < max_radius";
  if (iterations < 1) return "iterations must be >= 1";
  return {};
}

namespace {

// In-floor basis: e1 = Σr x projected on the floor (or y when x is nearly normal).
void floor_basis(const Eigen::Vector3d& n, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - n * n.x();
  if (x.norm() < 0.1) x = Eigen::Vector3d::UnitY() - n * n.y();
  e1 = x.normalized();
  e2 = n.cross(e1);
}

double wrap_half_turn(double a) {
  a = std::fmod(a, M_PI);
  if (a <= -M_PI / 2) a += M_PI;
  if (a > M_PI / 2) a -= M_PI;
  return a;
}

// Levenberg–Marquardt with a numeric Jacobian on a small parameter vector.
Eigen::VectorXd least_squares(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                              Eigen::VectorXd x, int iterations) {
  double lambda = 1e-3;
  Eigen::VectorXd r = f(x);
  double cost = r.squaredNorm();
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd j(r.size(), x.size());
    for (int p = 0; p < x.size(); ++p) {
      Eigen::VectorXd xp = x;
      const double h = 1e-6 * std::max(1.0, std::abs(x(p)));
      xp(p) += h;
      j.col(p) = (f(xp) - r) / h;
    }
    const Eigen::MatrixXd jtj = j.transpose() * j;
    const Eigen::VectorXd g = j.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 10; ++tries) {
      Eigen::MatrixXd a = jtj;
      a.diagonal() += lambda * (jtj.diagonal().array() + 1e-12).matrix();
      const Eigen::VectorXd step = a.ldlt().solve(-g);
      const Eigen::VectorXd xn = x + step;
      const Eigen::VectorXd rn = f(xn);
      if (rn.allFinite() && rn.squaredNorm() < cost) {
        x = xn, r = rn, cost = rn.squaredNorm();
        lambda = std::max(1e-9, lambda * 0.3);
        improved = true;
        if (step.norm() < 1e-9) return x;
        break;
      }
      lambda *= 10;
    }
    if (!improved) break;
  }
  return x;
}

// Geometric circle fit to 2-D points, started from the algebraic (Kåsa) fit, with the
// centre pushed away from `viewer` when the arc is short. Returns (cx, cy, r).
Eigen::Vector3d fit_circle(const std::vector<Eigen::Vector2d>& q, const Eigen::Vector2d& viewer,
                           double r_min, double r_max, int iterations) {
  Eigen::MatrixXd a(q.size(), 3);
  Eigen::VectorXd b(q.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < q.size(); ++k) {
    a.row(k) << 2 * q[k].x(), 2 * q[k].y(), 1.0;
    b(k) = q[k].squaredNorm();
    mean += q[k];
  }
  mean /= static_cast<double>(q.size());
  Eigen::Vector3d start;
  const Eigen::Vector3d sol = a.colPivHouseholderQr().solve(b);
  const double r2 = sol(2) + sol.head<2>().squaredNorm();
  const Eigen::Vector2d away = (mean - viewer).normalized();
  if (sol.allFinite() && r2 > 0 && std::sqrt(r2) >= r_min && std::sqrt(r2) <= r_max &&
      (sol.head<2>() - mean).dot(away) > 0) {
    start << sol(0), sol(1), std::sqrt(r2);
  } else {
    const double r0 = 0.5 * (r_min + r_max);
    start << mean + away * r0 * 0.6, r0;
  }
  auto residual = [&](const Eigen::VectorXd& p) {
    Eigen::VectorXd r(q.size());
    for (std::size_t k = 0; k < q.size(); ++k) r(k) = (q[k] - p.head<2>()).norm() - p(2);
    return r;
  };
  Eigen::VectorXd p = least_squares(residual, start, iterations);
  p(2) = std::clamp(p(2), r_min, r_max);
  return p.head<3>();
}

// Half the sampling interval along `d`: the median projection on d of the steps to the grid
// neighbours (i+1, j) and (i, j+1) inside the object, the coarser of the two. The extreme
// samples lie on average that far inside the true ends.
double half_spacing_along(const PointGrid& grid, const std::vector<std::size_t>& indices,
                          const Eigen::Vector3d& d) {
  std::vector<char> in(grid.size(), 0);
  for (std::size_t k : indices) in[k] = 1;
  std::vector<double> along_i, along_j;
  for (std::size_t k : indices) {
    const int i = static_cast<int>(k % grid.width), j = static_cast<int>(k / grid.width);
    if (i + 1 < grid.width && in[k + 1]) {
      along_i.push_back(std::abs((grid.points[k + 1] - grid.points[k]).cast<double>().dot(d)));
    }
    if (j + 1 < grid.height && in[k + grid.width]) {
      along_j.push_back(
          std::abs((grid.points[k + grid.width] - grid.points[k]).cast<double>().dot(d)));
    }
  }
  auto median = [](std::vector<double>& v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  return 0.5 * std::max(median(along_i), median(along_j));
}

}  // namespace

double yaw_in_floor(const Eigen::Vector3d& direction, const Eigen::Vector3d& floor_normal) {
  Eigen::Vector3d e1, e2;
  floor_basis(floor_normal.normalized(), e1, e2);
  return wrap_half_turn(std::atan2(direction.dot(e2), direction.dot(e1)));
}

std::optional<BottlePosture> estimate_bottle_posture(const PointGrid& grid,
                                                     const std::vector<std::size_t>& indices,
                                                     const Plane* floor,
                                                     const Eigen::Vector3d& viewpoint,
                                                     const BottlePostureOptions& o) {
  if (indices.size() < 6) return std::nullopt;
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(indices.size());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t k : indices) {
    pts.push_back(grid.points[k].cast<double>());
    centroid += pts.back();
  }
  centroid /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d pca_axis = eig.eigenvectors().col(2);

  BottlePosture out;
  out.points = pts.size();
  const double r_min = o.min_radius, r_max = o.max_radius;

  if (floor == nullptr) {
    // No floor: PCA axis, circle across it.
    Eigen::Vector3d e1 = pca_axis.unitOrthogonal(), e2 = pca_axis.cross(e1);
    std::vector<Eigen::Vector2d> q;
    double lo = 1e300, hi = -1e300;
    for (const auto& p : pts) {
      const Eigen::Vector3d d = p - centroid;
      q.emplace_back(d.dot(e1), d.dot(e2));
      lo = std::min(lo, d.dot(pca_axis));
      hi = std::max(hi, d.dot(pca_axis));
    }
    const Eigen::Vector3d v = viewpoint - centroid;
    const Eigen::Vector3d c = fit_circle(q, {v.dot(e1), v.dot(e2)}, r_min, r_max, o.iterations);
    out.axis = pca_axis;
    out.radius = c(2);
    out.length = hi - lo;
    out.center = centroid + c(0) * e1 + c(1) * e2 + 0.5 * (lo + hi) * pca_axis;
    out.standing = false;
    out.yaw = yaw_in_floor(pca_axis, Eigen::Vector3d::UnitZ());
    double ss = 0;
    for (std::size_t k = 0; k < q.size(); ++k) {
      ss += std::pow((q[k] - c.head<2>()).norm() - c(2), 2);
    }
    out.rms = std::sqrt(ss / q.size());
    return out;
  }

  const Eigen::Vector3d n = floor->normal.normalized();
  Eigen::Vector3d e1, e2;
  floor_basis(n, e1, e2);
  // Floor coordinates: (a, b) in the floor plane about the centroid's foot, h above the floor.
  const Eigen::Vector3d foot = centroid - n * floor->distance(centroid);
  std::vector<Eigen::Vector3d> q;
  double h_max = 0, horiz_lo1 = 1e300, horiz_hi1 = -1e300, horiz_lo2 = 1e300, horiz_hi2 = -1e300;
  for (const auto& p : pts) {
    const Eigen::Vector3d d = p - foot;
    q.emplace_back(d.dot(e1), d.dot(e2), floor->distance(p));
    h_max = std::max(h_max, q.back().z());
    horiz_lo1 = std::min(horiz_lo1, q.back().x());
    horiz_hi1 = std::max(horiz_hi1, q.back().x());
    horiz_lo2 = std::min(horiz_lo2, q.back().y());
    horiz_hi2 = std::max(horiz_hi2, q.back().y());
  }
  const double horizontal_extent = std::hypot(horiz_hi1 - horiz_lo1, horiz_hi2 - horiz_lo2);
  const Eigen::Vector3d vd = viewpoint - foot;
  const Eigen::Vector2d viewer(vd.dot(e1), vd.dot(e2));
  const bool standing = std::abs(pca_axis.dot(n)) > std::cos(o.standing_angle_deg * M_PI / 180) ||
                        h_max > horizontal_extent;
  out.standing = standing;

  if (standing) {
    std::vector<Eigen::Vector2d> flat;
    for (const auto& p : q) flat.emplace_back(p.x(), p.y());
    const Eigen::Vector3d c = fit_circle(flat, viewer, r_min, r_max, o.iterations);
    out.axis = n;
    out.radius = c(2);
    out.length = h_max;
    out.center = foot + c(0) * e1 + c(1) * e2 + 0.5 * h_max * n;
    out.yaw = std::numeric_limits<double>::quiet_NaN();
    double ss = 0;
    for (const auto& f : flat) ss += std::pow((f - c.head<2>()).norm() - c(2), 2);
    out.rms = std::sqrt(ss / flat.size());
    return out;
  }

  // Lying: axis in the floor plane at height r. Parameters (ψ, u, r): direction
  // d = (cos ψ, sin ψ), lateral unit w = (−sin ψ, cos ψ), the axis through u·w at height r.
  const Eigen::Vector3d pa = pca_axis - n * pca_axis.dot(n);
  const double psi0 = std::atan2(pa.dot(e2), pa.dot(e1));
  const double r0 = std::clamp(0.5 * h_max, r_min, r_max);
  const Eigen::Vector2d w0(-std::sin(psi0), std::cos(psi0));
  // The visible points lie on the sensor's side: start the axis behind them.
  const double toward_viewer = viewer.dot(w0) > 0 ? 1.0 : -1.0;
  Eigen::VectorXd x0(3);
  x0 << psi0, -toward_viewer * 0.5 * r0, r0;
  std::vector<Eigen::Vector3d> fit_points = q;
  auto residual = [&](const Eigen::VectorXd& x) {
    const Eigen::Vector2d w(-std::sin(x(0)), std::cos(x(0)));
    Eigen::VectorXd r(fit_points.size());
    for (std::size_t k = 0; k < fit_points.size(); ++k) {
      const Eigen::Vector3d& p = fit_points[k];
      const double lateral = Eigen::Vector2d(p.x(), p.y()).dot(w) - x(1);
      r(k) = std::hypot(lateral, p.z() - x(2)) - x(2);
    }
    return r;
  };
  Eigen::VectorXd x = least_squares(residual, x0, o.iterations);
  // The end cap's face lies inside the cylinder: drop points off the surface by more than
  // 3 robust σ (MAD) and refit on the rest.
  for (int round = 0; round < 2; ++round) {
    const Eigen::VectorXd r = residual(x);
    std::vector<double> abs_r(r.size());
    for (int k = 0; k < r.size(); ++k) abs_r[k] = std::abs(r(k));
    std::nth_element(abs_r.begin(), abs_r.begin() + abs_r.size() / 2, abs_r.end());
    const double cut = std::max(0.006, 3 * 1.4826 * abs_r[abs_r.size() / 2]);
    std::vector<Eigen::Vector3d> kept;
    for (int k = 0; k < r.size(); ++k) {
      if (std::abs(r(k)) < cut) kept.push_back(fit_points[k]);
    }
    if (kept.size() < 6 || kept.size() == fit_points.size()) break;
    fit_points = std::move(kept);
    x = least_squares(residual, x, o.iterations);
  }
  x(2) = std::clamp(x(2), r_min, r_max);
  const Eigen::Vector2d d(std::cos(x(0)), std::sin(x(0)));
  const Eigen::Vector2d w(-std::sin(x(0)), std::cos(x(0)));
  // The ends. The end nearer the sensor shows its cap face, whose points mark the end, but
  // range noise there runs along the axis (grazing view): take a trimmed extreme. The far end
  // shows only the rim, which the last samples fall short of by about half the sampling
  // interval: take the extreme, widened by that.
  std::vector<double> along;
  for (const auto& p : q) along.push_back(Eigen::Vector2d(p.x(), p.y()).dot(d));
  std::sort(along.begin(), along.end());
  const std::size_t trim = along.size() / 50;
  out.axis = (d.x() * e1 + d.y() * e2).normalized();
  const double margin = half_spacing_along(grid, indices, out.axis);
  const double mid_along = 0.5 * (along.front() + along.back());
  const bool viewer_at_hi = viewer.dot(d) > mid_along;
  double lo = viewer_at_hi ? along.front() - margin : along[trim];
  double hi = viewer_at_hi ? along[along.size() - 1 - trim] : along.back() + margin;
  const Eigen::Vector2d mid = 0.5 * (lo + hi) * d + x(1) * w;
  out.radius = x(2);
  out.length = hi - lo;
  out.center = foot + mid.x() * e1 + mid.y() * e2 + x(2) * n;
  out.yaw = wrap_half_turn(x(0));
  out.rms = std::sqrt(residual(x).squaredNorm() / fit_points.size());
  return out;
}

}  // namespace osr::cloud
