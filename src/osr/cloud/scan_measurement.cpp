#include "osr/cloud/scan_measurement.hpp"

#include <cmath>
#include <random>

#include "osr/core/error.hpp"

namespace osr::cloud {

std::string ScanMeasurementOptions::validate() const {
  if (auto e = psf.validate(); !e.empty()) return "psf: " + e;
  if (auto e = rht.validate(); !e.empty()) return "rht: " + e;
  if (auto e = segment.validate(); !e.empty()) return "segment: " + e;
  if (auto e = posture.validate(); !e.empty()) return "posture: " + e;
  if (!(floor_angle_deg > 0 && floor_angle_deg < 90)) return "floor_angle_deg must lie in (0, 90)";
  if (!(max_object_height > 0)) return "max_object_height must be > 0";
  if (!(remnant_distance > 0 && remnant_fraction > 0 && remnant_fraction <= 1)) {
    return "need remnant_distance > 0 and remnant_fraction in (0, 1]";
  }
  if (!(max_centre_offset > 0)) return "max_centre_offset must be > 0";
  if (!(max_rms > 0 && max_length > 0)) return "need max_rms > 0 and max_length > 0";
  return {};
}

namespace {

// Planes of the grid by the chosen method (RHT draws from a generator seeded with o.seed).
PlaneSet find_planes(const PointGrid& grid, const ScanMeasurementOptions& o) {
  const bool psf = o.method == PlaneMethod::kPsf;
  const NormalOptions& normal_options = psf ? o.psf.normals : o.rht.normals;
  const std::vector<Eigen::Vector3f> normals = compute_normals(grid, normal_options);
  if (psf) return find_planes_psf(grid, normals, o.psf);
  std::mt19937_64 rng(o.seed);
  return find_planes_rht(grid, normals, o.rht, rng);
}

// The first plane whose normal lies within floor_angle_deg of the method's expected floor
// normal (either sign); unset when none does.
std::optional<int> find_floor(const PlaneSet& planes, const ScanMeasurementOptions& o) {
  const bool psf = o.method == PlaneMethod::kPsf;
  const Eigen::Vector3d expected =
      (psf ? o.psf.expected_floor_normal : o.rht.expected_floor_normal).normalized();
  const double cos_floor = std::cos(o.floor_angle_deg * M_PI / 180);
  for (std::size_t p = 0; p < planes.planes.size(); ++p) {
    if (std::abs(planes.planes[p].normal.dot(expected)) >= cos_floor) return static_cast<int>(p);
  }
  return std::nullopt;
}

// Labels the points of planes (floor or other plane) in out.labels and returns the points
// left for segmentation: finite, on no plane, and (with a floor) 0 … max_object_height above it.
std::vector<char> label_planes(const PointGrid& grid, const ScanMeasurementOptions& o,
                               ScanMeasurement& out) {
  const Plane* floor = out.floor ? &out.planes.planes[*out.floor] : nullptr;
  std::vector<char> use(grid.size(), 0);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const int plane = out.planes.plane_of_point.empty() ? -1 : out.planes.plane_of_point[k];
    if (plane >= 0) {
      out.labels[k] = plane == out.floor ? kMeasuredFloor : kMeasuredPlane;
      continue;
    }
    if (!grid.points[k].allFinite()) continue;
    if (floor) {
      const double h = floor->distance(grid.points[k].cast<double>());
      if (h < 0 || h > o.max_object_height) continue;
    }
    use[k] = 1;
  }
  return use;
}

// Whether a segment is the noise tail of a plane other than the floor: remnant_fraction of
// its points within remnant_distance of that plane.
bool is_plane_remnant(const PointGrid& grid, const std::vector<std::size_t>& indices,
                      const ScanMeasurementOptions& o, const ScanMeasurement& out) {
  bool remnant = false;
  for (std::size_t p = 0; p < out.planes.planes.size() && !remnant; ++p) {
    if (static_cast<int>(p) == out.floor) continue;
    std::size_t near = 0;
    for (std::size_t k : indices) {
      near += std::abs(out.planes.planes[p].distance(grid.points[k].cast<double>())) <
              o.remnant_distance;
    }
    remnant = near >= o.remnant_fraction * static_cast<double>(indices.size());
  }
  return remnant;
}

// The bottle posture fitted to a segment, unset when the fit fails or is no bottle or can:
// centre far from the points' centroid, too rough, too long, or radius at a limit.
std::optional<BottlePosture> bottle_posture(const PointGrid& grid,
                                            const std::vector<std::size_t>& indices,
                                            const Plane* floor, const Eigen::Vector3d& viewpoint,
                                            const ScanMeasurementOptions& o) {
  auto posture = estimate_bottle_posture(grid, indices, floor, viewpoint, o.posture);
  if (!posture) return std::nullopt;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t k : indices) centroid += grid.points[k].cast<double>();
  centroid /= static_cast<double>(indices.size());
  if (!posture->center.allFinite() || (posture->center - centroid).norm() > o.max_centre_offset) {
    return std::nullopt;
  }
  if (posture->rms > o.max_rms || posture->length > o.max_length ||
      posture->radius <= o.posture.min_radius || posture->radius >= o.posture.max_radius) {
    return std::nullopt;
  }
  return posture;
}

}  // namespace

ScanMeasurement measure_scan(const PointGrid& grid, const ScanMeasurementOptions& o) {
  require_valid(o, "measure_scan");
  ScanMeasurement out;
  out.labels.assign(grid.size(), kMeasuredNone);
  out.planes = find_planes(grid, o);
  out.floor = find_floor(out.planes, o);
  const Plane* floor = out.floor ? &out.planes.planes[*out.floor] : nullptr;
  const Eigen::Vector3d viewpoint =
      o.method == PlaneMethod::kPsf ? o.psf.viewpoint : o.rht.viewpoint;
  const std::vector<char> use = label_planes(grid, o, out);
  for (auto& indices : segment_objects(grid, use, viewpoint, o.segment)) {
    if (is_plane_remnant(grid, indices, o, out)) continue;
    const std::optional<BottlePosture> posture = bottle_posture(grid, indices, floor, viewpoint, o);
    if (!posture) continue;
    const auto id = static_cast<std::uint32_t>(out.objects.size());
    for (std::size_t k : indices) out.labels[k] = kMeasuredObjectBase + id;
    out.objects.push_back({*posture, std::move(indices)});
  }
  return out;
}

}  // namespace osr::cloud
