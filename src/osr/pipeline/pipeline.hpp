#pragma once
// The Fig. 3 pipeline stepping on a sensor head and a robot body: each step runs the current
// state's work (pipeline_state.hpp names the states) with the methods it is given, and the
// pure decide() picks the next state. It sees only head::SensorHead, robot::RobotBody and the
// methods' interfaces, so simulation and hardware are interchangeable; it does no I/O and
// draws nothing — an observer receives a StageView at the end of every state's work.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "osr/cloud/bottle_posture.hpp"
#include "osr/core/point_grid.hpp"
#include "osr/head/sensor_head.hpp"
#include "osr/pipeline/pipeline_options.hpp"
#include "osr/pipeline/pipeline_state.hpp"
#include "osr/robot/robot_body.hpp"
#include "osr/vision/track_loop.hpp"

namespace osr::pipeline {

// The running control's answer for one step (robot::ApproachController behind it).
struct DriveCommand {
  double v = 0.0, omega = 0.0;  // m/s, rad/s
  bool arrived = false;         // the target is at the goal: stop
};
// From the target and the goal (where the target should come to lie), both Σr (x, y).
using ApproachLaw =
    std::function<DriveCommand(const Eigen::Vector2d& target, const Eigen::Vector2d& goal)>;

// Waits while a person is too near (drive and arms stopped); false when the wait timed out.
using SafetyGate = std::function<bool()>;

struct GraspResult {
  bool reached = false;  // the hand got to the target and closed (false: out of reach)
  cv::Mat hand_eye;      // the hand-eye view at the end of the servo (may be empty)
};
// The hand-eye sequence (§10.3) on the right arm for a target measured in Σr; calls `gate`
// before every motion.
using GraspSequence = std::function<GraspResult(
    robot::RobotBody& body, const cloud::BottlePosture& target, const SafetyGate& gate)>;

// True when the safety scan shows a person within the configured safety distance.
using PersonCheck =
    std::function<bool(const robot::SafetyScan& scan, const robot::RobotConfig& config)>;

// A detection the LRF took part in (vision/lrf_fusion.hpp behind it): its box on the left
// image and, when a body of the scan confirmed it, that body's centre (Σr, m).
struct ScanDetection {
  cv::Rect2d box;
  std::optional<Eigen::Vector3d> centre_robot;
};
// From the left image, a tilt scan taken from where it was grabbed (Σr) and the head's angles
// at the grab.
using ScanDetector = std::function<std::vector<ScanDetection>(
    const cv::Mat& left, const PointGrid& scan, const geometry::MotorAngles& angles)>;

// Stereo on a tracked target (pipeline/stereo_check.hpp behind it): from the stereo pair (with
// the head's angles at the grab) and the target's box on the left image, the centre (Σr, m) of
// an object standing out of the floor in the box; nullopt when there is none.
using StereoCheck = std::function<std::optional<Eigen::Vector3d>(const head::StereoFrame& frame,
                                                                 const cv::Rect2d& box)>;

struct Methods {
  vision::BoxDetector detect;  // boxes on the left image
  // Optional (PipelineOptions::lrf_search): detection with a sweep of the LRF, for the views
  // where the camera alone finds nothing.
  ScanDetector detect_with_scan;
  // Optional: a located target within PipelineOptions::stereo_range_m is looked at by
  // stereo first; one it finds nothing standing out of the floor at is given up unscanned.
  StereoCheck stereo;
  ApproachLaw approach;
  GraspSequence grasp;
  PersonCheck person_near;
};

enum class EventKind { kTransition, kSafetyStop, kSafetyClear };
const char* to_string(EventKind kind);  // "transition", "safety_stop", "safety_clear"

// One entry of the typed event log.
struct Event {
  EventKind kind = EventKind::kTransition;
  double time_s = 0.0;  // head clock
  State from = State::kSearch, to = State::kSearch;
  Outcome outcome = Outcome::kNothingFound;
  std::string reason;
  int target = -1;  // index into PipelineRun::targets, −1 when none
};

// One target the pipeline pursued (confirmed), and what became of it.
struct TargetRecord {
  double started_s = 0.0, ended_s = 0.0;
  std::optional<Eigen::Vector3d> track_point;   // Σr when located: the track's ground point
  std::optional<cloud::BottlePosture> posture;  // Σr at the last measurement
  robot::Pose2d measured_from;                  // odometry when it was measured
  Eigen::Vector2d centre_odom = Eigen::Vector2d::Zero();  // last known, odometry frame
  std::optional<Eigen::Vector2d> detected_odom;           // where the camera's detection put it
  int grasp_attempts = 0;
  int rescans = 0;
  std::optional<robot::Bin> bin;
  bool collected = false;
  FailureCause cause = FailureCause::kNone;
  // PipelineOptions::sensing_only: measured, and the approach or grasp it needed not run.
  bool not_executed = false;
};

struct StageTiming {
  double wall_s = 0.0, sim_s = 0.0;
  // Of wall_s, the time inside the head's frame grabs and scans: on a simulated head the
  // rendering and ray casting of the world, not the pipeline's own computation.
  double sensor_wall_s = 0.0;
  int runs = 0;
};

struct PipelineRun {
  std::vector<Event> events;
  std::vector<TargetRecord> targets;
  std::map<State, StageTiming> timing;
  std::vector<robot::Pose2d> path;  // odometry after every step that drove
  int safety_stops = 0;
  int frames = 0;           // stereo frames grabbed
  int tracking_frames = 0;  // of which while confirming and tracking
  double tracking_wall_s = 0.0, tracking_sim_s = 0.0;
  double sim_s = 0.0, wall_s = 0.0;
  bool time_limit = false;  // stopped by max_seconds
};

// What an observer sees at the end of a state's work (pointers valid during the call only).
struct StageView {
  State state = State::kSearch;
  Outcome outcome = Outcome::kNothingFound;
  double time_s = 0.0;
  const cv::Mat* left = nullptr;  // the last left image (may be empty)
  std::optional<cv::Rect2d> box;  // the detection or track on it
  const cv::Mat* hand_eye = nullptr;
  const robot::SafetyScan* safety = nullptr;
  const PointGrid* grid = nullptr;                     // the last tilt scan, Σr
  const std::vector<std::uint32_t>* labels = nullptr;  // its measurement labels
  const std::vector<robot::Pose2d>* path = nullptr;
  const TargetRecord* target = nullptr;
  int target_index = -1;  // into PipelineRun::targets
  robot::Pose2d odometry;
};
using StageObserver = std::function<void(const StageView&)>;

class Pipeline {
 public:
  // Throws InvalidOptions on invalid options; every method must be set.
  Pipeline(head::SensorHead& head, robot::RobotBody& body, Methods methods,
           const PipelineOptions& options = {});
  ~Pipeline();

  // Runs the current state's work once and moves on; false once in kDone (or out of time).
  bool step();
  // Steps until done or max_seconds of head time have passed.
  const PipelineRun& run();

  void set_observer(StageObserver observer);
  State state() const;
  const PipelineRun& result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace osr::pipeline
