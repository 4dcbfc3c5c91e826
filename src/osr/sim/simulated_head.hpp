#pragma once
// The simulated sensor head: head::SensorHead over the simulated street. Cameras are rendered
// (camera_renderer.hpp), the URG-04LX simulated (lrf_simulator.hpp), the three stepping motors
// move in whole pulses with speed and acceleration limits, and a simulated clock advances by
// what each action takes, so the pipeline runs faster than real time and deterministically.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "osr/head/sensor_head.hpp"
#include "osr/sim/camera_renderer.hpp"
#include "osr/sim/lrf_simulator.hpp"
#include "osr/sim/scene.hpp"

namespace osr::sim {

// Trapezoidal speed profile of one head axis.
struct MotorDynamics {
  double max_speed = 1.5;         // rad/s of the head axis
  double max_acceleration = 6.0;  // rad/s²
  std::string validate() const;
  // Seconds a move of `distance` rad takes from standstill to standstill.
  double move_time(double distance) const;
};

struct SimulatedHeadOptions {
  MotorDynamics pan, tilt, roll;       // per axis (α, β, γ)
  double settle_s = 0.02;              // s, settling after any move before the head is still
  double frame_period_s = 1.0 / 30.0;  // s, camera frame time (the chapter's up to 30 fps)
  CameraOptions camera;                // rendering and sensor noise
  UrgErrorModel urg_model;             // LRF error sources
  std::uint64_t seed = 1;              // LRF and sensor noise (same seed, same bytes)
  std::string validate() const;
};

class SimulatedHead : public head::SensorHead {
 public:
  // Owns its copy of the scene. The robot stands at `world_from_robot` until moved.
  SimulatedHead(Scene scene, const geometry::HeadGeometry& geometry, const UrgParameters& urg = {},
                const SimulatedHeadOptions& options = {},
                const geometry::Transform& world_from_robot = geometry::Transform::Identity());

  // head::SensorHead
  const geometry::HeadGeometry& geometry() const override { return geometry_; }
  const UrgParameters& urg() const override { return urg_; }
  head::Duration now() const override { return now_; }
  void wait(head::Duration duration) override;
  geometry::MotorAngles angles() const override;
  std::optional<head::Duration> move_to(const geometry::MotorAngles& target) override;
  head::StereoFrame grab_stereo() override;
  lrf::RawScanLine scan() override;

  // The simulation's own side, for ground truth and for driving the robot.
  const Scene& scene() const { return scene_; }
  Scene& scene() { return scene_; }
  geometry::MotorPulses pulses() const { return pulses_; }
  const geometry::Transform& world_from_robot() const { return world_from_robot_; }
  void set_world_from_robot(const geometry::Transform& world_from_robot);
  // The last grab's renderings with their per-pixel primitive maps.
  const StereoImages& last_render() const { return last_render_; }
  // The truth of the last scan's steps.
  const std::vector<StepTruth>& last_scan_truth() const { return last_scan_truth_; }
  const SimulatedHeadOptions& options() const { return options_; }

 private:
  Scene scene_;
  geometry::HeadGeometry geometry_;
  UrgParameters urg_;
  SimulatedHeadOptions options_;
  geometry::Transform world_from_robot_;
  StereoRenderer renderer_;
  geometry::MotorPulses pulses_;
  head::Duration now_{0};
  std::uint64_t frames_ = 0;
  std::mt19937_64 rng_;
  StereoImages last_render_;
  std::vector<StepTruth> last_scan_truth_;
};

// A tilt scan on the simulated head with its truth: the raw scans (scan_raw.txt), the labelled
// point grid in Σr (scan.pcd) and the per-step truth.
struct SimulatedTiltScan {
  lrf::RawTiltScan raw;
  PointGrid grid;                             // WIDTH = steps, HEIGHT = lines; NaN holes
  std::vector<std::vector<StepTruth>> truth;  // [line][step]
};

// Runs head::tilt_scan on `head` and collects the truth of every line.
SimulatedTiltScan simulate_tilt_scan(SimulatedHead& head, const head::TiltSweep& sweep);

}  // namespace osr::sim
