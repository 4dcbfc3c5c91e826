#include "osr/cloud/bottle_posture.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

#include "osr/core/error.hpp"

namespace osr::cloud {

std::string BottlePostureOptions::validate() const {
  if (!(standing_angle_deg > 0 && standing_angle_deg < 90)) {
    return "standing_angle_deg must lie in (0, 90)";
  }
  if (!(min_radius > 0 && max_radius > min_radius)) return "need 0 < min_radius < max_radius";
  if (iterations < 1) return "iterations must be >= 1";
  if (!(profile_bin > 0)) return "profile_bin must be > 0";
  if (!(body_tolerance > 0 && body_tolerance < 1)) return "body_tolerance must lie in (0, 1)";
  if (!(range_sigma_near >= 0 && range_sigma_fraction >= 0))
    return "range_sigma_near and range_sigma_fraction must be >= 0";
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

// Without a grid there are no sampling lines: half the median distance from a point to its
// nearest neighbour in the object (of at most 256 points, evenly taken).
double half_spacing_unorganised(const PointGrid& grid, const std::vector<std::size_t>& indices) {
  if (indices.size() < 2) return 0.0;
  const std::size_t stride = (indices.size() + 255) / 256;
  std::vector<double> nearest;
  for (std::size_t a = 0; a < indices.size(); a += stride) {
    float best = std::numeric_limits<float>::max();
    for (std::size_t b = 0; b < indices.size(); ++b) {
      if (b != a)
        best = std::min(best, (grid.points[indices[a]] - grid.points[indices[b]]).squaredNorm());
    }
    nearest.push_back(std::sqrt(static_cast<double>(best)));
  }
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return 0.5 * nearest[nearest.size() / 2];
}

// Half the sampling interval along `d`: the median projection on d of the steps to the grid
// neighbours (i+1, j) and (i, j+1) inside the object, the coarser of the two. The extreme
// samples lie on average that far inside the true ends.
double half_spacing_along(const PointGrid& grid, const std::vector<std::size_t>& indices,
                          const Eigen::Vector3d& d) {
  if (grid.height == 1) return half_spacing_unorganised(grid, indices);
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

// Which points belong to the body of a bottle, from a profile along its axis: `along` (m) is
// each point's position on the axis, `value` what the body makes large (lying: the height of
// the cross-section's top, 2r on the body, r + r_neck at the neck; standing: the distance
// from the axis). Stretches of `bin` whose value (80th percentile) falls more than
// `drop` × the body's (the upper quartile of the stretches': the body is most of a bottle, all
// of a can) are not body, stripped only from the ends `from_low`/`from_high` allow (shoulder,
// neck and cap are at one end) and never half the object. Stretches of fewer than 3 points
// cannot tell and go with their neighbours.
std::vector<char> body_mask(const std::vector<double>& along, const std::vector<double>& value,
                            double bin, double drop, bool from_low, bool from_high) {
  std::vector<char> keep(along.size(), 1);
  if (along.empty()) return keep;
  const double lo = *std::min_element(along.begin(), along.end());
  std::vector<std::size_t> bin_of(along.size());
  std::size_t bins = 0;
  for (std::size_t k = 0; k < along.size(); ++k) {
    bin_of[k] = static_cast<std::size_t>((along[k] - lo) / bin);
    bins = std::max(bins, bin_of[k] + 1);
  }
  std::vector<std::vector<double>> per_bin(bins);
  for (std::size_t k = 0; k < along.size(); ++k) per_bin[bin_of[k]].push_back(value[k]);
  std::vector<double> level(bins, std::nan("")), levels;
  for (std::size_t b = 0; b < bins; ++b) {
    auto& v = per_bin[b];
    if (v.size() < 3) continue;
    const std::size_t at = std::min(v.size() - 1, static_cast<std::size_t>(0.8 * v.size()));
    std::nth_element(v.begin(), v.begin() + at, v.end());
    level[b] = v[at];
    levels.push_back(v[at]);
  }
  if (levels.empty()) return keep;
  std::sort(levels.begin(), levels.end());
  const double ref = levels[std::min(levels.size() - 1, (3 * levels.size()) / 4)];
  const double low = ref * (1 - drop);
  const auto strippable = [&](std::size_t b) { return !(level[b] >= low); };  // NaN too
  std::size_t n_lo = 0, n_hi = 0;
  while (from_low && n_lo < bins && strippable(n_lo)) ++n_lo;
  while (from_high && n_hi < bins && strippable(bins - 1 - n_hi)) ++n_hi;
  std::size_t body_lo = 0, body_hi = bins;  // body bins [body_lo, body_hi)
  if (n_lo >= n_hi) {
    body_lo = std::min(n_lo, bins / 2);
  } else {
    body_hi = bins - std::min(n_hi, bins / 2);
  }
  for (std::size_t k = 0; k < along.size(); ++k) {
    keep[k] = bin_of[k] >= body_lo && bin_of[k] < body_hi;
  }
  return keep;
}

// Of the points `keep` marks, those within 3 robust σ (MAD, at least 6 mm) of the surface.
std::vector<char> inliers(const Eigen::VectorXd& residuals, std::vector<char> keep) {
  std::vector<double> abs_r;
  for (int k = 0; k < residuals.size(); ++k) {
    if (keep[k]) abs_r.push_back(std::abs(residuals(k)));
  }
  if (abs_r.empty()) return keep;
  std::nth_element(abs_r.begin(), abs_r.begin() + abs_r.size() / 2, abs_r.end());
  const double cut = std::max(0.006, 3 * 1.4826 * abs_r[abs_r.size() / 2]);
  for (int k = 0; k < residuals.size(); ++k) keep[k] = keep[k] && std::abs(residuals(k)) < cut;
  return keep;
}

// The object's points (Σr), their centroid and their principal axis: the eigenvector of the
// covariance with the largest eigenvalue (§7.6.2 step 3).
struct ObjectPoints {
  std::vector<Eigen::Vector3d> pts;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d pca_axis;
};

ObjectPoints principal_components(const PointGrid& grid, const std::vector<std::size_t>& indices) {
  ObjectPoints obj;
  obj.pts.reserve(indices.size());
  for (std::size_t k : indices) {
    obj.pts.push_back(grid.points[k].cast<double>());
    obj.centroid += obj.pts.back();
  }
  obj.centroid /= static_cast<double>(obj.pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : obj.pts) cov += (p - obj.centroid) * (p - obj.centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  obj.pca_axis = eig.eigenvectors().col(2);
  return obj;
}

// No floor: the PCA axis, a circle fitted in the plane across it, the extent along it; yaw
// about Σr's z, never standing.
BottlePosture posture_without_floor(const ObjectPoints& obj, const Eigen::Vector3d& viewpoint,
                                    const BottlePostureOptions& o) {
  const Eigen::Vector3d& pca_axis = obj.pca_axis;
  const Eigen::Vector3d& centroid = obj.centroid;
  Eigen::Vector3d e1 = pca_axis.unitOrthogonal(), e2 = pca_axis.cross(e1);
  std::vector<Eigen::Vector2d> q;
  double lo = 1e300, hi = -1e300;
  for (const auto& p : obj.pts) {
    const Eigen::Vector3d d = p - centroid;
    q.emplace_back(d.dot(e1), d.dot(e2));
    lo = std::min(lo, d.dot(pca_axis));
    hi = std::max(hi, d.dot(pca_axis));
  }
  const Eigen::Vector3d v = viewpoint - centroid;
  const Eigen::Vector3d c =
      fit_circle(q, {v.dot(e1), v.dot(e2)}, o.min_radius, o.max_radius, o.iterations);
  BottlePosture out;
  out.points = obj.pts.size();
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

// The points in floor coordinates: (a, b) along (e1, e2) in the floor plane about the
// centroid's foot, h above the floor (floor_basis); the viewpoint likewise.
struct FloorView {
  Eigen::Vector3d n, e1, e2;         // Σr: the floor normal (unit) and the in-floor basis
  Eigen::Vector3d foot;              // Σr: the centroid dropped onto the floor
  std::vector<Eigen::Vector3d> q;    // (a, b, h) of each point, m
  double h_max = 0;                  // m: the highest point above the floor (≥ 0)
  double horizontal_extent = 0;      // m: the diagonal of the (a, b) bounding box
  Eigen::Vector3d viewpoint_offset;  // Σr: viewpoint − foot
  Eigen::Vector2d viewer;            // (a, b) of the viewpoint
};

FloorView floor_view(const ObjectPoints& obj, const Plane& floor,
                     const Eigen::Vector3d& viewpoint) {
  FloorView f;
  f.n = floor.normal.normalized();
  floor_basis(f.n, f.e1, f.e2);
  f.foot = obj.centroid - f.n * floor.distance(obj.centroid);
  double horiz_lo1 = 1e300, horiz_hi1 = -1e300, horiz_lo2 = 1e300, horiz_hi2 = -1e300;
  for (const auto& p : obj.pts) {
    const Eigen::Vector3d d = p - f.foot;
    f.q.emplace_back(d.dot(f.e1), d.dot(f.e2), floor.distance(p));
    f.h_max = std::max(f.h_max, f.q.back().z());
    horiz_lo1 = std::min(horiz_lo1, f.q.back().x());
    horiz_hi1 = std::max(horiz_hi1, f.q.back().x());
    horiz_lo2 = std::min(horiz_lo2, f.q.back().y());
    horiz_hi2 = std::max(horiz_hi2, f.q.back().y());
  }
  f.horizontal_extent = std::hypot(horiz_hi1 - horiz_lo1, horiz_hi2 - horiz_lo2);
  f.viewpoint_offset = viewpoint - f.foot;
  f.viewer = Eigen::Vector2d(f.viewpoint_offset.dot(f.e1), f.viewpoint_offset.dot(f.e2));
  return f;
}

// Step 3's test: standing when the PCA axis lies within standing_angle_deg of the floor
// normal or the object is taller than it is wide.
bool is_standing(const Eigen::Vector3d& pca_axis, const FloorView& f,
                 const BottlePostureOptions& o) {
  return std::abs(pca_axis.dot(f.n)) > std::cos(o.standing_angle_deg * M_PI / 180) ||
         f.h_max > f.horizontal_extent;
}

// The circle (cx, cy, r) of a standing bottle in floor coordinates: fitted to every point
// projected on the floor, then twice to the body alone (the neck and cap are narrower and
// pull the circle toward the sensor), stripped from the top only. `body`: the body's points
// of the last refit, empty when fewer than 6 were left.
Eigen::Vector3d fit_standing_circle(const std::vector<Eigen::Vector2d>& flat,
                                    const std::vector<double>& heights,
                                    const Eigen::Vector2d& viewer, const BottlePostureOptions& o,
                                    std::vector<Eigen::Vector2d>& body) {
  Eigen::Vector3d c = fit_circle(flat, viewer, o.min_radius, o.max_radius, o.iterations);
  for (int round = 0; round < 2; ++round) {
    std::vector<double> radial(flat.size());
    Eigen::VectorXd res(flat.size());
    for (std::size_t k = 0; k < flat.size(); ++k) {
      radial[k] = (flat[k] - c.head<2>()).norm();
      res(k) = radial[k] - c(2);
    }
    const std::vector<char> keep =
        inliers(res, body_mask(heights, radial, o.profile_bin, o.body_tolerance, false, true));
    std::vector<Eigen::Vector2d> kept;
    for (std::size_t k = 0; k < flat.size(); ++k) {
      if (keep[k]) kept.push_back(flat[k]);
    }
    if (kept.size() < 6) break;
    body = std::move(kept);
    c = fit_circle(body, viewer, o.min_radius, o.max_radius, o.iterations);
  }
  return c;
}

// The circle of a standing body with its radius from the silhouette, only the centre fitted;
// `c` (cx, cy, r) as fit_standing_circle gave it when the centre fit fails.
//
// The arc the LRF sees is short and noisy (σ 5–10 mm on a 30 mm radius), so its curvature
// says little: the fitted radius comes out 10–15 mm short and the centre that much toward
// the sensor. The silhouette says more: seen from afar, the body spans its full diameter
// across the line of sight, and the outermost beams fall short of the rims by half a beam
// interval on average.
Eigen::Vector3d circle_from_silhouette(const PointGrid& grid,
                                       const std::vector<std::size_t>& indices,
                                       const std::vector<Eigen::Vector2d>& body, const FloorView& f,
                                       const BottlePostureOptions& o, Eigen::Vector3d c) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& b : body) mean += b;
  mean /= static_cast<double>(body.size());
  const Eigen::Vector2d sight = (mean - f.viewer).normalized();
  const Eigen::Vector2d across(-sight.y(), sight.x());
  double lo_w = 1e300, hi_w = -1e300;
  for (const auto& b : body) {
    lo_w = std::min(lo_w, b.dot(across));
    hi_w = std::max(hi_w, b.dot(across));
  }
  const double margin =
      half_spacing_along(grid, indices, (across.x() * f.e1 + across.y() * f.e2).normalized());
  const double r_width = std::clamp(0.5 * (hi_w - lo_w) + margin, o.min_radius, o.max_radius);
  auto centre_residual = [&](const Eigen::VectorXd& p) {
    Eigen::VectorXd r(body.size());
    for (std::size_t k = 0; k < body.size(); ++k) r(k) = (body[k] - p).norm() - r_width;
    return r;
  };
  Eigen::VectorXd start(2);
  start << mean + sight * (r_width * 0.6);
  const Eigen::VectorXd centre = least_squares(centre_residual, start, o.iterations);
  if (centre.allFinite()) c << centre(0), centre(1), r_width;
  return c;
}

// Step 3, standing: the axis along the floor normal through the circle's centre, length the
// height of the top, yaw NaN.
BottlePosture standing_posture(const PointGrid& grid, const std::vector<std::size_t>& indices,
                               const FloorView& f, const BottlePostureOptions& o) {
  std::vector<Eigen::Vector2d> flat;
  std::vector<double> heights;
  for (const auto& p : f.q) {
    flat.emplace_back(p.x(), p.y());
    heights.push_back(p.z());
  }
  std::vector<Eigen::Vector2d> body;
  Eigen::Vector3d c = fit_standing_circle(flat, heights, f.viewer, o, body);
  if (body.size() >= 6) c = circle_from_silhouette(grid, indices, body, f, o, c);
  BottlePosture out;
  out.points = f.q.size();
  out.standing = true;
  out.axis = f.n;
  out.radius = c(2);
  out.length = f.h_max;
  out.center = f.foot + c(0) * f.e1 + c(1) * f.e2 + 0.5 * f.h_max * f.n;
  out.yaw = std::numeric_limits<double>::quiet_NaN();
  double ss = 0;
  for (const auto& p : flat) ss += std::pow((p - c.head<2>()).norm() - c(2), 2);
  out.rms = std::sqrt(ss / flat.size());
  return out;
}

// Distance of each point (a, b, h) from the surface of the lying cylinder x = (ψ, u, r):
// direction d = (cos ψ, sin ψ), lateral unit w = (−sin ψ, cos ψ), the axis through u·w at
// height r.
Eigen::VectorXd lying_residuals(const Eigen::VectorXd& x, const std::vector<Eigen::Vector3d>& pts) {
  const Eigen::Vector2d w(-std::sin(x(0)), std::cos(x(0)));
  Eigen::VectorXd r(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Eigen::Vector3d& p = pts[k];
    const double lateral = Eigen::Vector2d(p.x(), p.y()).dot(w) - x(1);
    r(k) = std::hypot(lateral, p.z() - x(2)) - x(2);
  }
  return r;
}

// The start (ψ, u, r) of the lying fit: ψ of the PCA axis projected on the floor, r half the
// height, the axis behind the visible points (they lie on the sensor's side).
Eigen::VectorXd lying_start(const Eigen::Vector3d& pca_axis, const FloorView& f,
                            const BottlePostureOptions& o) {
  const Eigen::Vector3d pa = pca_axis - f.n * pca_axis.dot(f.n);
  const double psi0 = std::atan2(pa.dot(f.e2), pa.dot(f.e1));
  const double r0 = std::clamp(0.5 * f.h_max, o.min_radius, o.max_radius);
  const Eigen::Vector2d w0(-std::sin(psi0), std::cos(psi0));
  const double toward_viewer = f.viewer.dot(w0) > 0 ? 1.0 : -1.0;
  Eigen::VectorXd x0(3);
  x0 << psi0, -toward_viewer * 0.5 * r0, r0;
  return x0;
}

// Step 4's cylinder (ψ, u, r) fitted to every point, then refitted to the body alone, at most
// three times, until the body stops shrinking; r clamped to [min_radius, max_radius].
// `fit_points`: the points of the last fit.
//
// A bottle narrows at its shoulder and neck (a third of a 1.5 l bottle's length): their
// points would tilt the fitted axis by 10° and more, and the fit hides them by turning the
// cylinder until they lie on its flank, so its residuals cannot tell them. Their height can:
// the LRF looks down on a lying bottle and sees the top of every cross-section (body_mask).
// Of the body's points, those far off the surface (end faces, stray returns) are dropped too.
Eigen::VectorXd fit_lying_cylinder(const std::vector<Eigen::Vector3d>& q, const Eigen::VectorXd& x0,
                                   const BottlePostureOptions& o,
                                   std::vector<Eigen::Vector3d>& fit_points) {
  fit_points = q;
  auto residual = [&](const Eigen::VectorXd& x) { return lying_residuals(x, fit_points); };
  Eigen::VectorXd x = least_squares(residual, x0, o.iterations);
  for (int round = 0; round < 3; ++round) {
    const Eigen::Vector2d dir(std::cos(x(0)), std::sin(x(0)));
    std::vector<double> along(q.size()), heights(q.size());
    for (std::size_t k = 0; k < q.size(); ++k) {
      along[k] = Eigen::Vector2d(q[k].x(), q[k].y()).dot(dir);
      heights[k] = q[k].z();
    }
    const std::vector<char> keep =
        inliers(lying_residuals(x, q),
                body_mask(along, heights, o.profile_bin, 0.5 * o.body_tolerance, true, true));
    std::vector<Eigen::Vector3d> kept;
    for (std::size_t k = 0; k < q.size(); ++k) {
      if (keep[k]) kept.push_back(q[k]);
    }
    if (kept.size() < 6) break;
    const bool same = kept.size() == fit_points.size();
    fit_points = std::move(kept);
    x = least_squares(residual, x, o.iterations);
    if (same) break;
  }
  x(2) = std::clamp(x(2), o.min_radius, o.max_radius);
  return x;
}

// Step 4's ends [lo, hi] along the fitted direction d of the cylinder x = (ψ, u, r), in floor
// coordinates; `margin` is half the sampling interval along the axis.
//
// The end nearer the sensor shows its face (base or cap), whose points mark the end; range
// noise there runs along the axis, so the outermost of them lies 1–2 σ beyond it (15 mm at
// 2 m): take the median of the points within 2 σ of the outermost. The far end shows only
// the rim, which the last samples fall short of by about half the sampling interval: take the
// extreme, widened by that.
std::pair<double, double> lying_ends(const FloorView& f, const Eigen::VectorXd& x, double margin,
                                     const BottlePostureOptions& o) {
  const Eigen::Vector2d d(std::cos(x(0)), std::sin(x(0)));
  const Eigen::Vector2d w(-std::sin(x(0)), std::cos(x(0)));
  std::vector<double> along;
  for (const auto& p : f.q) along.push_back(Eigen::Vector2d(p.x(), p.y()).dot(d));
  std::sort(along.begin(), along.end());
  const double mid_along = 0.5 * (along.front() + along.back());
  const bool viewer_at_hi = f.viewer.dot(d) > mid_along;
  const Eigen::Vector2d near_end = (viewer_at_hi ? along.back() : along.front()) * d + x(1) * w;
  const double range = Eigen::Vector3d(near_end.x() - f.viewer.x(), near_end.y() - f.viewer.y(),
                                       x(2) - f.viewpoint_offset.dot(f.n))
                           .norm();
  const double window = 2 * std::max(o.range_sigma_near, o.range_sigma_fraction * range);
  std::vector<double> face;
  for (double a : along) {
    if (viewer_at_hi ? a >= along.back() - window : a <= along.front() + window) face.push_back(a);
  }
  const double face_end = face[face.size() / 2];  // sorted, as `along`
  const double lo = viewer_at_hi ? along.front() - margin : face_end;
  const double hi = viewer_at_hi ? face_end : along.back() + margin;
  return {lo, hi};
}

// Step 4, lying: the axis in the floor plane at height r, its centre midway between the ends.
BottlePosture lying_posture(const PointGrid& grid, const std::vector<std::size_t>& indices,
                            const Eigen::Vector3d& pca_axis, const FloorView& f,
                            const BottlePostureOptions& o) {
  std::vector<Eigen::Vector3d> fit_points;
  const Eigen::VectorXd x = fit_lying_cylinder(f.q, lying_start(pca_axis, f, o), o, fit_points);
  const Eigen::Vector2d d(std::cos(x(0)), std::sin(x(0)));
  const Eigen::Vector2d w(-std::sin(x(0)), std::cos(x(0)));
  BottlePosture out;
  out.points = f.q.size();
  out.standing = false;
  out.axis = (d.x() * f.e1 + d.y() * f.e2).normalized();
  const auto [lo, hi] = lying_ends(f, x, half_spacing_along(grid, indices, out.axis), o);
  const Eigen::Vector2d mid = 0.5 * (lo + hi) * d + x(1) * w;
  out.radius = x(2);
  out.length = hi - lo;
  out.center = f.foot + mid.x() * f.e1 + mid.y() * f.e2 + x(2) * f.n;
  out.yaw = wrap_half_turn(x(0));
  out.rms = std::sqrt(lying_residuals(x, fit_points).squaredNorm() / fit_points.size());
  return out;
}

}  // namespace

double yaw_in_floor(const Eigen::Vector3d& direction, const Eigen::Vector3d& floor_normal) {
  Eigen::Vector3d e1, e2;
  floor_basis(floor_normal.normalized(), e1, e2);
  return wrap_half_turn(std::atan2(direction.dot(e2), direction.dot(e1)));
}

// §7.6.2: principal components, then the floor's view of the points, the standing test, and
// the posture of a standing or a lying bottle.
std::optional<BottlePosture> estimate_bottle_posture(const PointGrid& grid,
                                                     const std::vector<std::size_t>& indices,
                                                     const Plane* floor,
                                                     const Eigen::Vector3d& viewpoint,
                                                     const BottlePostureOptions& o) {
  require_valid(o, "estimate_bottle_posture");
  if (indices.size() < 6) return std::nullopt;
  const ObjectPoints obj = principal_components(grid, indices);
  if (floor == nullptr) return posture_without_floor(obj, viewpoint, o);
  const FloorView f = floor_view(obj, *floor, viewpoint);
  if (is_standing(obj.pca_axis, f, o)) return standing_posture(grid, indices, f, o);
  return lying_posture(grid, indices, obj.pca_axis, f, o);
}

}  // namespace osr::cloud
