#pragma once
// `osr eval scan`: the LRF measuring path (PSF or RHT, segmentation, bottle posture) scored
// against truth on many scenes. Source "sim": the simulator's street scenes (seeds
// first_seed…), scanned by the simulated head's tilt sweep as `osr sim scene` does, with the
// simulator's point labels and litter truth. Source "synthetic": synthetic::random_scene rendered
// by the geometric URG model of cloud/synthetic_scene.hpp.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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

// The figures of one group of scored objects; unset where the group has nothing to measure.
struct GroupFigures {
  std::size_t objects = 0;   // scored
  std::size_t detected = 0;  // a measured centre within the match distance
  std::size_t pose_ok = 0;   // detected with the right pose (lying / standing)
  std::optional<double> detection_rate, pose_accuracy;
  std::optional<double> center_error_mm_median, center_error_mm_p90;
  std::optional<double> axis_error_deg_median, axis_error_deg_p90;
  std::optional<double> yaw_error_deg_median, yaw_error_deg_p90;  // lying, pose right
};

// One scored object (ScanEvalOptions::list_objects).
struct ScoredObject {
  std::uint64_t seed = 0;
  std::size_t object = 0;  // index in the scene's truth
  sim::LitterClass cls = sim::LitterClass::kBottle;
  bool standing = false;
  double distance = 0;  // m, horizontal from the robot
  std::size_t points = 0;
  bool detected = false, pose_correct = false;
  double center_error_mm = 0;
  Eigen::Vector3d center_offset_mm = Eigen::Vector3d::Zero();  // measured − true, Σr
  double axis_error_deg = 0, yaw_error_deg = 0;
};

struct ScanEvalReport {
  ScanSource source = ScanSource::kSimulator;
  cloud::PlaneMethod method = cloud::PlaneMethod::kPsf;
  int scenes = 0;
  std::uint64_t first_seed = 0;
  std::string data;                                     // what was measured, for a person
  std::string should_detect;                            // which objects are scored
  int floor_found = 0;                                  // scenes whose floor was found
  std::optional<double> floor_precision, floor_recall;  // over the ground-labelled points
  std::optional<double> plane_angle_error_deg;          // median over the found floors
  GroupFigures all;
  std::size_t unmatched_objects = 0;  // measured objects matching no true one
  std::optional<std::size_t> not_scored_out_of_range, not_scored_too_few_points;  // sim only
  std::vector<std::pair<std::string, GroupFigures>> by_class;                     // "bottle", "can"
  std::vector<std::pair<std::string, GroupFigures>> by_distance;  // near band, far band
  std::optional<double> ms_median;                                // measure_scan per scene
  std::optional<std::vector<ScoredObject>> per_object;            // with list_objects
  double goal_center_error_mm = 10.0, goal_axis_error_deg = 3.0;  // issue 6's goals (medians)
};

// Runs the evaluation. Throws InvalidOptions on invalid options.
ScanEvalReport evaluate_scans(const ScanEvalOptions& options, const geometry::HeadGeometry& head);

// The report's JSON (`osr eval scan --json`): the overall figures at the top level, then
// by_class, by_distance and per_object.
nlohmann::json to_json(const ScanEvalReport& report);

}  // namespace osr::eval
