#include "osr/sim/ray_cast.hpp"

#include <algorithm>
#include <cmath>

#include "osr/core/point_grid.hpp"

namespace osr::sim {
namespace {

constexpr double kEps = 1e-7;

// Does the ray pass the bounding sphere before t_best?
inline bool passes_bound(const Primitive& p, const Ray& ray, double t_best) {
  const Eigen::Vector3d oc = p.bound_centre - ray.origin;
  const double tca = oc.dot(ray.direction);
  const double r = p.bound_radius;
  if (tca + r < 0 || tca - r > t_best) return false;
  return oc.squaredNorm() - tca * tca <= r * r;
}

// Local-frame intersections; each returns t (or infinity) and sets the local normal.
double hit_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h,
               Eigen::Vector3d& n) {
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  int axis = -1;
  double sign = 1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (o[i] < -h[i] || o[i] > h[i]) return std::numeric_limits<double>::infinity();
      continue;
    }
    const double inv = 1.0 / d[i];
    double t0 = (-h[i] - o[i]) * inv, t1 = (h[i] - o[i]) * inv;
    double s = -1;
    if (t0 > t1) {
      std::swap(t0, t1);
      s = 1;
    }
    if (t0 > t_near) {
      t_near = t0;
      axis = i;
      sign = s;
    }
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return std::numeric_limits<double>::infinity();
  }
  if (t_far < kEps || axis < 0) return std::numeric_limits<double>::infinity();
  if (t_near < kEps) return std::numeric_limits<double>::infinity();  // inside: ignore
  n = Eigen::Vector3d::Zero();
  n[axis] = sign;
  return t_near;
}

// Hits above z_top (a lost cap) do not count, nor does the top disc then: the neck is open.
double hit_revolution(const LitterKind& k, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                      Eigen::Vector3d& n, double z_top) {
  double best = std::numeric_limits<double>::infinity();
  const auto& p = k.profile;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double z0 = p[i - 1].x(), z1 = p[i].x();
    if (z1 - z0 < 1e-9) continue;
    const double slope = (p[i].y() - p[i - 1].y()) / (z1 - z0);
    const double a = p[i - 1].y() - slope * z0;
    const double ra = a + slope * o.z();
    const double qa = d.x() * d.x() + d.y() * d.y() - slope * slope * d.z() * d.z();
    const double qb = 2 * (o.x() * d.x() + o.y() * d.y() - slope * ra * d.z());
    const double qc = o.x() * o.x() + o.y() * o.y() - ra * ra;
    double roots[2];
    int count = 0;
    if (std::abs(qa) < 1e-14) {
      if (std::abs(qb) < 1e-14) continue;
      roots[count++] = -qc / qb;
    } else {
      const double disc = qb * qb - 4 * qa * qc;
      if (disc < 0) continue;
      const double sq = std::sqrt(disc);
      const double r0 = (-qb - sq) / (2 * qa), r1 = (-qb + sq) / (2 * qa);
      roots[count++] = std::min(r0, r1);
      roots[count++] = std::max(r0, r1);
    }
    for (int j = 0; j < count; ++j) {
      const double t = roots[j];
      if (t < kEps || t >= best) continue;
      const double z = o.z() + t * d.z();
      if (z < z0 || z > z1 || z > z_top) continue;
      const double r = a + slope * z;
      if (r <= 0) continue;
      best = t;
      const Eigen::Vector3d q = o + t * d;
      n = Eigen::Vector3d(q.x(), q.y(), -slope * r).normalized();
      break;
    }
  }
  // The closing discs at both ends.
  for (int end = 0; end < 2; ++end) {
    if (end == 1 && z_top < p.back().x()) continue;
    const Eigen::Vector2d& knot = end == 0 ? p.front() : p.back();
    if (std::abs(d.z()) < 1e-15) continue;
    const double t = (knot.x() - o.z()) / d.z();
    if (t < kEps || t >= best) continue;
    const Eigen::Vector3d q = o + t * d;
    if (q.x() * q.x() + q.y() * q.y() > knot.y() * knot.y()) continue;
    best = t;
    n = Eigen::Vector3d(0, 0, end == 0 ? -1 : 1);
  }
  return best;
}

double hit_sphere(const Eigen::Vector3d& c, double r, const Ray& ray) {
  const Eigen::Vector3d oc = ray.origin - c;
  const double b = oc.dot(ray.direction);
  const double cc = oc.squaredNorm() - r * r;
  const double h = b * b - cc;
  if (h < 0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(h);
  return t > kEps ? t : std::numeric_limits<double>::infinity();
}

double hit_capsule(const Eigen::Vector3d& pa, const Eigen::Vector3d& pb, double r, const Ray& ray) {
  const Eigen::Vector3d ba = pb - pa, oa = ray.origin - pa;
  const Eigen::Vector3d& rd = ray.direction;
  const double baba = ba.dot(ba), bard = ba.dot(rd), baoa = ba.dot(oa), rdoa = rd.dot(oa),
               oaoa = oa.dot(oa);
  const double a = baba - bard * bard;
  const double b = baba * rdoa - baoa * bard;
  const double c = baba * oaoa - baoa * baoa - r * r * baba;
  const double h = b * b - a * c;
  if (h >= 0 && a > 1e-15) {
    const double t = (-b - std::sqrt(h)) / a;
    const double y = baoa + t * bard;
    if (y > 0 && y < baba) return t > kEps ? t : std::numeric_limits<double>::infinity();
    const Eigen::Vector3d oc = y <= 0 ? oa : Eigen::Vector3d(ray.origin - pb);
    const double b2 = rd.dot(oc), c2 = oc.dot(oc) - r * r, h2 = b2 * b2 - c2;
    if (h2 > 0) {
      const double t2 = -b2 - std::sqrt(h2);
      return t2 > kEps ? t2 : std::numeric_limits<double>::infinity();
    }
  }
  return std::numeric_limits<double>::infinity();
}

// Intersects one primitive; on a hit closer than `best` updates it.
inline void test_primitive(const Scene& scene, int index, const Ray& ray, Hit& best) {
  const Primitive& p = scene.primitives[static_cast<std::size_t>(index)];
  if (!passes_bound(p, ray, best.t)) return;
  const Eigen::Matrix3d& rot = p.world_from_local_rotation;
  switch (p.shape) {
    case Shape::kBox: {
      const Eigen::Vector3d o = rot.transpose() * (ray.origin - p.world_from_local_translation);
      const Eigen::Vector3d d = rot.transpose() * ray.direction;
      Eigen::Vector3d n;
      const double t = hit_box(o, d, p.size, n);
      if (t < best.t) {
        best.t = t;
        best.primitive = index;
        best.local = o + t * d;
        best.normal = rot * n;
      }
      break;
    }
    case Shape::kRevolution: {
      const LitterKind& k = litter_catalog()[static_cast<std::size_t>(p.kind)];
      const LitterWear* wear = worn_litter(scene, p);
      Eigen::Vector3d o = rot.transpose() * (ray.origin - p.world_from_local_translation);
      Eigen::Vector3d d = rot.transpose() * ray.direction;
      // A crushed body is the round one stretched: intersect the round one, same t.
      if (wear) o = wear->unsquash(o), d = wear->unsquash(d);
      const double z_top = wear && wear->cap_off ? k.cap_z0 : k.length;
      Eigen::Vector3d n;
      const double t = hit_revolution(k, o, d, n, z_top);
      if (t < best.t) {
        best.t = t;
        best.primitive = index;
        best.local = o + t * d;  // the round shape's point: labels and caps keep their place
        best.normal = rot * (wear ? wear->worn_normal(n) : n);
      }
      break;
    }
    case Shape::kSphere: {
      const double t = hit_sphere(p.world_from_local_translation, p.size.x(), ray);
      if (t < best.t) {
        best.t = t;
        best.primitive = index;
        const Eigen::Vector3d q = ray.origin + t * ray.direction;
        best.normal = (q - p.world_from_local_translation).normalized();
        best.local = rot.transpose() * (q - p.world_from_local_translation);
      }
      break;
    }
    case Shape::kCapsule: {
      const Eigen::Vector3d axis = rot.col(2) * p.size.y();
      const Eigen::Vector3d pa = p.world_from_local_translation - axis;
      const Eigen::Vector3d pb = p.world_from_local_translation + axis;
      const double t = hit_capsule(pa, pb, p.size.x(), ray);
      if (t < best.t) {
        best.t = t;
        best.primitive = index;
        const Eigen::Vector3d q = ray.origin + t * ray.direction;
        const Eigen::Vector3d ba = pb - pa;
        const double h = std::clamp((q - pa).dot(ba) / ba.squaredNorm(), 0.0, 1.0);
        best.normal = (q - pa - h * ba).normalized();
        best.local = rot.transpose() * (q - p.world_from_local_translation);
      }
      break;
    }
  }
}

double segment_distance_2d(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double h = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - a - h * ab).norm();
}

}  // namespace

Hit cast_ray(const Scene& scene, const Ray& ray, double t_max, std::span<const int> candidates,
             bool use_candidates, int skip) {
  Hit best;
  best.t = t_max;
  if (ray.direction.z() < 0 && ray.origin.z() > 0) {
    const double t = -ray.origin.z() / ray.direction.z();
    if (t < best.t) {
      best.t = t;
      best.primitive = kGroundPrimitive;
      best.normal = Eigen::Vector3d::UnitZ();
      best.local = ray.origin + t * ray.direction;
    }
  }
  if (use_candidates) {
    for (int i : candidates)
      if (i != skip) test_primitive(scene, i, ray, best);
  } else {
    const int n = static_cast<int>(scene.primitives.size());
    for (int i = 0; i < n; ++i)
      if (i != skip) test_primitive(scene, i, ray, best);
  }
  if (!best.hit()) best.t = std::numeric_limits<double>::infinity();
  if (best.normal.dot(ray.direction) > 0) best.normal = -best.normal;
  return best;
}

bool any_hit(const Scene& scene, const Ray& ray, double t_max, std::span<const int> candidates,
             bool use_candidates) {
  Hit best;
  best.t = t_max;
  if (use_candidates) {
    for (int i : candidates) {
      test_primitive(scene, i, ray, best);
      if (best.hit()) return true;
    }
    return false;
  }
  const int n = static_cast<int>(scene.primitives.size());
  for (int i = 0; i < n; ++i) {
    test_primitive(scene, i, ray, best);
    if (best.hit()) return true;
  }
  return false;
}

std::uint32_t hit_label(const Scene& scene, const Hit& hit) {
  if (hit.primitive == kGroundPrimitive) return kLabelFloor;
  if (hit.primitive < 0) return kLabelNone;
  return scene.primitives[static_cast<std::size_t>(hit.primitive)].label;
}

double surface_distance(const Scene& scene, int primitive, const Eigen::Vector3d& q) {
  if (primitive == kGroundPrimitive) return std::abs(q.z());
  const Primitive& p = scene.primitives.at(static_cast<std::size_t>(primitive));
  const Eigen::Vector3d l =
      p.world_from_local_rotation.transpose() * (q - p.world_from_local_translation);
  switch (p.shape) {
    case Shape::kBox: {
      const Eigen::Vector3d d = l.cwiseAbs() - p.size;
      const double outside = d.cwiseMax(0.0).norm();
      const double inside = std::min(d.maxCoeff(), 0.0);
      return std::abs(outside + inside);
    }
    case Shape::kSphere:
      return std::abs(l.norm() - p.size.x());
    case Shape::kCapsule: {
      const double z = std::clamp(l.z(), -p.size.y(), p.size.y());
      return std::abs((l - Eigen::Vector3d(0, 0, z)).norm() - p.size.x());
    }
    case Shape::kRevolution: {
      // Worn: measured on the round shape, so within a factor `crush` of the true distance.
      const LitterWear* wear = worn_litter(scene, p);
      const Eigen::Vector3d r = wear ? wear->unsquash(l) : l;
      const auto& prof = litter_catalog()[static_cast<std::size_t>(p.kind)].profile;
      const Eigen::Vector2d pt(r.z(), std::hypot(r.x(), r.y()));
      double best = segment_distance_2d(pt, {prof.front().x(), 0.0}, prof.front());
      best = std::min(best, segment_distance_2d(pt, prof.back(), {prof.back().x(), 0.0}));
      for (std::size_t i = 1; i < prof.size(); ++i)
        best = std::min(best, segment_distance_2d(pt, prof[i - 1], prof[i]));
      return best;
    }
  }
  return std::numeric_limits<double>::infinity();
}

double distance_to_label(const Scene& scene, std::uint32_t label, const Eigen::Vector3d& q) {
  double best = std::numeric_limits<double>::infinity();
  if (label == kLabelFloor) best = std::abs(q.z());
  for (std::size_t i = 0; i < scene.primitives.size(); ++i)
    if (scene.primitives[i].label == label)
      best = std::min(best, surface_distance(scene, static_cast<int>(i), q));
  return best;
}

}  // namespace osr::sim
