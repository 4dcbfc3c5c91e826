#include "osr/cloud/scan_measurement.hpp"

#include <cmath>
#include <random>
#include <utility>

#include "osr/cloud/point_neighbours.hpp"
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
  if (auto e = knn.validate(); !e.empty()) return "knn: " + e;
  if (!(min_grid_normal_fraction >= 0 && min_grid_normal_fraction <= 1)) {
    return "min_grid_normal_fraction must lie in [0, 1]";
  }
  if (!(min_file_normal_fraction >= 0 && min_file_normal_fraction <= 1)) {
    return "min_file_normal_fraction must lie in [0, 1]";
  }
  return {};
}

namespace {

std::size_t count_finite(const std::vector<Eigen::Vector3f>& normals) {
  std::size_t n = 0;
  for (const auto& v : normals) n += v.allFinite();
  return n;
}

// The file's normals made unit (NaN where missing or zero); empty unless enough points
// have one.
std::vector<Eigen::Vector3f> usable_file_normals(const PointGrid& grid,
                                                 const std::vector<Eigen::Vector3f>* file,
                                                 const ScanMeasurementOptions& o) {
  if (!file || file->size() != grid.size()) return {};
  std::vector<Eigen::Vector3f> n(grid.size(), PointGrid::hole());
  std::size_t have = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const Eigen::Vector3f& v = (*file)[k];
    if (!grid.points[k].allFinite() || !v.allFinite() || !(v.norm() > 1e-6f)) continue;
    n[k] = v.normalized() * (v.x() < 0 ? -1.0f : 1.0f);
    ++have;
  }
  if (static_cast<double>(have) < o.min_file_normal_fraction * grid.count_valid()) return {};
  return n;
}

// The grid flattened to one row (height 1): the same points at the same indices, measured
// without grid neighbours.
PointGrid flattened(const PointGrid& grid) {
  PointGrid flat;
  flat.width = static_cast<int>(grid.size());
  flat.height = grid.size() > 0 ? 1 : 0;
  flat.points = grid.points;
  flat.labels = grid.labels;
  return flat;
}

// The method on normals of either kind: all of them, or a lattice's.
PlaneSet run_method(const PointGrid& grid, const SampledNormals& normals,
                    const ScanMeasurementOptions& o) {
  if (o.method == PlaneMethod::kPsf) return find_planes_psf(grid, normals, o.psf);
  std::mt19937_64 rng(o.seed);
  return find_planes_rht(grid, normals, o.rht, rng);
}

// A cloud without a grid: the file's normals, else k-d-tree normals of the lattice the method
// samples (PSF's voters, RHT's support test).
ScanPlanes unorganised_planes(const PointGrid& flat, const std::vector<Eigen::Vector3f>* file,
                              const ScanMeasurementOptions& o) {
  ScanPlanes out;
  const bool psf = o.method == PlaneMethod::kPsf;
  const int step = psf ? lattice_step(flat, o.psf.vote_stride, o.psf.max_voters)
                       : lattice_step(flat, o.rht.support_normal_stride, o.rht.max_support_normals);
  SampledNormals normals;
  const std::vector<Eigen::Vector3f> from_file = usable_file_normals(flat, file, o);
  if (!from_file.empty()) {
    out.normals = NormalSource::kFile;
    normals = sample_normals(flat, from_file, step);
    out.normals_computed = 0;
  } else {
    out.normals = NormalSource::kNearestNeighbours;
    KnnNormalOptions knn = o.knn;
    knn.viewpoint = psf ? o.psf.viewpoint : o.rht.viewpoint;
    const PointNeighbours neighbours(flat);
    normals = compute_knn_normals_sampled(flat, neighbours, knn, step);
    out.normals_computed = (flat.size() + step - 1) / step;
  }
  out.points_with_normals = normals.size();
  // Fewer valid points than a plane needs hold no plane: an empty answer. More, and none with a
  // normal, and the method cannot run.
  if (normals.size() == 0 &&
      flat.count_valid() >= static_cast<std::size_t>(o.psf.support.min_points)) {
    throw Error(std::string("no point has a normal (") + to_string(out.normals) +
                "): the points do not span a surface within " + std::to_string(o.knn.max_span) +
                " m of each other, so no plane finder can run");
  }
  out.planes = run_method(flat, normals, o);
  return out;
}

}  // namespace

const char* to_string(NormalSource s) {
  switch (s) {
    case NormalSource::kGrid:
      return "organised";
    case NormalSource::kNearestNeighbours:
      return "unorganised_knn";
    case NormalSource::kFile:
      return "file_normals";
  }
  return "?";
}

ScanPlanes find_scan_planes(const PointGrid& grid, const std::vector<Eigen::Vector3f>* file_normals,
                            const ScanMeasurementOptions& o) {
  require_valid(o, "find_scan_planes");
  OSR_CHECK(grid.consistent(), "find_scan_planes: an inconsistent grid");
  if (grid.height > 1) {
    const bool psf = o.method == PlaneMethod::kPsf;
    const std::vector<Eigen::Vector3f> normals =
        compute_normals(grid, psf ? o.psf.normals : o.rht.normals);
    const std::size_t have = count_finite(normals), valid = grid.count_valid();
    if (have > 0 && static_cast<double>(have) >= o.min_grid_normal_fraction * valid) {
      ScanPlanes out;
      out.normals = NormalSource::kGrid;
      out.points_with_normals = have;
      out.normals_computed = grid.size();
      if (psf) {
        out.planes = find_planes_psf(grid, normals, o.psf);
      } else {
        std::mt19937_64 rng(o.seed);
        out.planes = find_planes_rht(grid, normals, o.rht, rng);
      }
      return out;
    }
    return unorganised_planes(flattened(grid), file_normals, o);
  }
  return unorganised_planes(grid, file_normals, o);
}

namespace {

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
  return measure_scan(grid, nullptr, o);
}

ScanMeasurement measure_scan(const PointGrid& grid_in,
                             const std::vector<Eigen::Vector3f>* file_normals,
                             const ScanMeasurementOptions& o) {
  require_valid(o, "measure_scan");
  ScanMeasurement out;
  out.labels.assign(grid_in.size(), kMeasuredNone);
  ScanPlanes planes = find_scan_planes(grid_in, file_normals, o);
  out.normals = planes.normals;
  out.points_with_normals = planes.points_with_normals;
  out.normals_computed = planes.normals_computed;
  out.planes = std::move(planes.planes);
  // Without a usable grid, segmentation and posture take the points as one row too.
  const PointGrid flat =
      grid_in.height > 1 && out.normals != NormalSource::kGrid ? flattened(grid_in) : PointGrid();
  const PointGrid& grid = flat.size() > 0 ? flat : grid_in;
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
