#pragma once
// The Fig. 3 pipeline cleaning simulated streets, scored against the truth (issue 14):
// `osr demo` runs one scene, `osr eval pick` many. The simulated OSR-02 (sim::SimulatedRobot)
// and head share one clock; the pipeline sees only their interfaces; the truth (what went into
// which bin, who came too close) comes from the simulation afterwards.

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "osr/pipeline/pipeline.hpp"
#include "osr/pipeline/robot_methods.hpp"
#include "osr/sim/simulated_robot.hpp"
#include "osr/vision/litter_cascade.hpp"

namespace osr::eval {

struct PickOptions {
  pipeline::PipelineOptions pipeline = default_pick_pipeline();
  pipeline::GraspSequenceOptions grasp;
  double max_seconds = 600.0;    // simulated seconds per scene
  double match_radius_m = 0.25;  // a target measured this close to an item is that item
  // The cascade's confidence threshold while searching: below the model's own (recall first;
  // CONFIRM, the tracker and the LRF's measurement weed out false detections).
  double min_confidence = 0.3;
  // Stereo looks at a located target within 2 m before the LRF (pipeline/stereo_check.hpp).
  bool stereo_check = true;
  std::string validate() const;
  // The pipeline options the pick evaluation and the demo use (tuned on seeds < 1000).
  static pipeline::PipelineOptions default_pick_pipeline();
};

// One litter item of the scene and what became of it.
struct PickItem {
  int object = -1;                                        // index into Scene::litter
  std::string cls;                                        // "bottle" or "can"
  std::string kind;                                       // the catalogue's name
  bool steel = false;                                     // a steel can (the magnetic sensor fires)
  Eigen::Vector3d true_centre = Eigen::Vector3d::Zero();  // Σw
  double true_yaw = 0.0;                                  // rad, Σw, mod π (NaN standing)
  bool standing = false;
  int target = -1;  // the pipeline target that pursued it (last), −1 when none
  std::optional<Eigen::Vector3d> measured_centre;  // Σw, from the last measurement
  std::optional<double> measured_yaw;              // Σw
  std::optional<double> position_error_m, yaw_error_deg;
  int grasp_attempts = 0;
  bool collected = false;
  std::optional<robot::Bin> bin;
  bool mis_sorted = false;
  std::string failure;  // "" when collected; "not_detected", "lost", "mis_measured", …
  double started_s = 0.0, ended_s = 0.0;
};

struct PickSummary {
  int scenes = 0;
  int present = 0, collected = 0;
  double collected_ratio = 0.0;
  int grasp_attempts = 0, grasps_held = 0;
  double grasp_success_rate = 0.0;
  int mis_sorted = 0, safety_stops = 0;
  // Every time a pedestrian's body touched the robot's footprint (sim::SimulatedRobot), of
  // which while the robot moved; motions the safety controller halted.
  int pedestrian_contacts = 0, contacts_while_moving = 0, protective_stops = 0;
  double sim_seconds = 0.0, wall_seconds = 0.0;
  double mean_seconds_per_item = 0.0;  // simulated
  int measured = 0;
  double mean_position_error_m = 0.0, max_position_error_m = 0.0;
  double mean_yaw_error_deg = 0.0, max_yaw_error_deg = 0.0;
  std::map<std::string, int> failures;  // by cause
};

struct PickSceneResult {
  std::uint64_t seed = 0;
  pipeline::PipelineRun run;
  std::vector<PickItem> items;
  PickSummary summary;
  std::vector<sim::PedestrianContact> contacts;  // the truth: who touched the robot, when
};

// Views of a scene's run while it goes (the demo's monitor and clouds).
using PickObserver = std::function<void(const pipeline::StageView& view)>;

// The robot cleaning street scene `seed` (sim::make_street_scene with its seed-chosen light).
// Throws InvalidOptions on invalid options; the cascade must be trained.
PickSceneResult run_pick_scene(std::uint64_t seed, const vision::LitterCascadeModel& cascade,
                               const PickOptions& options = {}, const PickObserver& observer = {});

struct PickEvalOptions {
  int scenes = 10;
  std::uint64_t first_seed = 1000;  // held out: tune below 1000
  PickOptions pick;
  std::string validate() const;
};

struct PickEvalReport {
  std::string model;
  std::uint64_t first_seed = 0;
  PickSummary summary;
  std::vector<PickSummary> per_scene;
};

PickEvalReport evaluate_pick(
    const vision::LitterCascadeModel& cascade, const std::string& model_name,
    const PickEvalOptions& options,
    const std::function<void(int scene, const PickSummary&)>& progress = {});

// Adds `scene` into `total` (counts summed, means re-weighted).
void accumulate(PickSummary& total, const PickSummary& scene);

// The cascade as the pipeline's detector: its boxes at `min_confidence` (the model is kept by
// reference: it must outlive the detector).
vision::BoxDetector cascade_detector(const vision::LitterCascadeModel& cascade,
                                     double min_confidence);

// The cascade fused with a tilt scan's bodies (measured_bodies, vision::detect_litter_fused) as
// the pipeline's detector with the LRF, at `min_confidence` (the model and the geometry are kept
// by reference).
pipeline::ScanDetector cascade_scan_detector(const vision::LitterCascadeModel& cascade,
                                             double min_confidence,
                                             const geometry::HeadGeometry& geometry);

nlohmann::json to_json(const PickSummary& summary);
nlohmann::json to_json(const PickItem& item);
nlohmann::json to_json(const pipeline::Event& event);
// report.json of the demo: the summary's keys at the top level, then targets and events.
nlohmann::json to_json(const PickSceneResult& result);
nlohmann::json to_json(const PickEvalReport& report);

}  // namespace osr::eval
