#pragma once
// `osr eval scan`: the LRF measuring path (PSF or RHT, segmentation, bottle posture) scored
// against truth on many scenes. Source "sim": the simulator's street scenes (seeds
// first_seed…), scanned by the simulated head's tilt sweep as `osr sim scene` does, with the
// simulator's point labels and litter truth. Source "synthetic": synthetic::random_scene rendered
// by the geometric URG model of cloud/synthetic_scene.hpp.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/core/point_grid.hpp"
#include "osr/eval/scan_evaluation.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/head/sensor_head.hpp"
#include "osr/sim/scene.hpp"

namespace osr::eval {

enum class ScanSource { kSimulator, kSynthetic };

struct ScanEvalOptions {
  ScanSource source = ScanSource::kSimulator;
  int scenes = 6;                // scenes to score
  std::uint64_t first_seed = 1;  // sim: scene seeds first_seed … first_seed + scenes − 1;
                                 // synthetic: the seed of the scene and noise generators
  cloud::PlaneMethod method = cloud::PlaneMethod::kPsf;
  eval::ScoreOptions score;   // matching, and which objects should be detected
  head::TiltSweep sweep;      // sim: the tilt sweep (osr sim scene's: 0°…40°, 100 lines)
  bool list_objects = false;  // add "per_object": one entry per scored object
  std::string validate() const;
};

// One simulated capture to measure: the tilt scan's labelled grid (Σr), its truth, and the
// sensor position (the tilt pivot) for the measurement's viewpoint.
struct SimulatedScanCase {
  PointGrid grid;
  eval::ScanTruth truth;
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
};

// The truth of the litter of `scene` for a robot at `world_from_robot`: floor z_w = 0, object k
// (label 100 + k) with its centre and axis in Σr, class, radius, length and pose.
eval::ScanTruth scan_truth(const sim::Scene& scene, const geometry::Transform& world_from_robot);

// The head's angles when `osr sim scene` grabs its stereo pair, before the tilt sweep.
inline constexpr geometry::MotorAngles kImageAngles = geometry::kStandardHeadAngles;

// The capture `osr sim scene --seed seed` makes, point for point: the street scene of `seed`
// (sim::make_street_scene), the robot at Σw's origin, the head's noise seeded by `seed`; the
// head grabs a stereo pair at kImageAngles (which advances the clock and the noise), then
// runs the tilt sweep.
SimulatedScanCase simulated_scan_case(std::uint64_t seed, const geometry::HeadGeometry& head,
                                      const head::TiltSweep& sweep = {});

// Runs the evaluation and returns its report: floor_precision, floor_recall,
// plane_angle_error_deg, centre/axis/yaw error medians, detection_rate and unmatched_objects over
// all scored objects, then the same per class ("by_class") and per distance band ("by_distance":
// 0.5–1.25 m, 1.25–2 m), and with list_objects each scored object's figures. Throws
// InvalidOptions on invalid options.
nlohmann::json evaluate_scans(const ScanEvalOptions& options, const geometry::HeadGeometry& head);

}  // namespace osr::eval
