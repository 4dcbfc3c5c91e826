#pragma once
// The LRF measuring path of chapter §3.2 on one organised grid: planes out (PSF or RHT),
// the floor among them, the rest segmented into objects, and each object's bottle posture.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "osr/cloud/bottle_posture.hpp"
#include "osr/cloud/knn_normals.hpp"
#include "osr/cloud/plane.hpp"
#include "osr/cloud/psf.hpp"
#include "osr/cloud/rht.hpp"
#include "osr/cloud/segmentation.hpp"
#include "osr/core/point_grid.hpp"

namespace osr::cloud {

enum class PlaneMethod { kPsf, kRht };

// Where the normals PSF and RHT use came from: grid neighbours (Eq. 19–23) of an organised
// cloud; k-d-tree neighbours of a cloud without a usable grid; the file's own normals.
enum class NormalSource { kGrid, kNearestNeighbours, kFile };
const char* to_string(NormalSource source);  // "organised", "unorganised_knn", "file_normals"

struct ScanMeasurementOptions {
  PlaneMethod method = PlaneMethod::kPsf;  // how planes are found
  PsfOptions psf;
  RhtOptions rht;
  SegmentOptions segment;
  BottlePostureOptions posture;
  // deg: the floor is the first plane whose normal is this close to psf/rht's expected
  // floor normal (§7.3: about 15°; 20° so that a 15° error in the predicted attitude holds).
  double floor_angle_deg = 20.0;
  double max_object_height = 0.5;  // m: points higher above the floor are not objects
  // m: an object whose points lie mostly (remnant_fraction) this close to a plane other than
  // the floor is that plane's noise tail (the URG's σ reaches 15 mm at 3 m), not an object.
  double remnant_distance = 0.05;
  double remnant_fraction = 0.8;
  // m: a fitted centre farther than this from the centroid of its points is a failed fit.
  double max_centre_offset = 0.25;
  // What a bottle or can cannot be: a fit whose points lie farther than max_rms (m, RMS) from
  // its surface (pedestrians' legs, shrubs), longer than max_length (m), or with its radius
  // at posture.min_radius or max_radius (the fit ran into the limit).
  double max_rms = 0.02;
  double max_length = 0.4;
  std::uint64_t seed = 1;  // RHT's random draws
  // A cloud without a grid (height 1), or an organised one whose grid neighbours give normals
  // to fewer than this share of its valid points (a grid mostly holes), is measured as an
  // unorganised cloud: k-d-tree normals (knn), neighbours and cubes instead of the grid's.
  double min_grid_normal_fraction = 0.3;
  KnnNormalOptions knn;  // its viewpoint is psf/rht's
  // Of a cloud without a grid, the file's normals are used when at least this share of its
  // valid points has one (finite, non-zero); else they are computed (knn).
  double min_file_normal_fraction = 0.5;
  std::string validate() const;
};

struct ScanObject {
  BottlePosture posture;
  std::vector<std::size_t> indices;  // grid indices of its points
};

// Point labels of a measurement (as PointGrid labels; the PLY colours).
enum MeasuredLabel : std::uint32_t {
  kMeasuredNone = 0,         // unassigned or hole
  kMeasuredFloor = 1,        // the floor plane
  kMeasuredPlane = 2,        // another plane (wall, kerb)
  kMeasuredObjectBase = 100  // object k: 100 + k
};

struct ScanMeasurement {
  PlaneSet planes;
  std::optional<int> floor;  // index into planes.planes; unset when no plane is floor-like
  std::vector<ScanObject> objects;
  std::vector<std::uint32_t> labels;           // per grid point, MeasuredLabel
  NormalSource normals = NormalSource::kGrid;  // the path taken
  std::size_t points_with_normals = 0;         // of those computed (a lattice's, for speed)
  std::size_t normals_computed = 0;            // the points whose normal was sought
};

// The planes of a cloud by options.method, on the path its layout allows (NormalSource):
// `file_normals` (one per point, NaN where none; may be null) are used for a cloud without a
// grid. Throws osr::Error when no point has a normal (a method cannot run: a line, a
// handful of points), naming the path.
struct ScanPlanes {
  PlaneSet planes;
  NormalSource normals = NormalSource::kGrid;
  std::size_t points_with_normals = 0, normals_computed = 0;
};
ScanPlanes find_scan_planes(const PointGrid& grid, const std::vector<Eigen::Vector3f>* file_normals,
                            const ScanMeasurementOptions& options);

// Planes, floor, objects and their postures. `file_normals` as find_scan_planes.
ScanMeasurement measure_scan(const PointGrid& grid, const ScanMeasurementOptions& options);
ScanMeasurement measure_scan(const PointGrid& grid,
                             const std::vector<Eigen::Vector3f>* file_normals,
                             const ScanMeasurementOptions& options);

}  // namespace osr::cloud
