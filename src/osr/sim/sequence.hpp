#pragma once
// A driving sequence on the simulated head: the robot drives toward the nearest litter object
// while pedestrians cross; per frame the stereo images and the truth boxes (for tracking).

#include <cstdint>
#include <functional>
#include <string>

#include "osr/geometry/standard_pose.hpp"
#include "osr/head/sensor_head.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/truth.hpp"

namespace osr::sim {

struct SequenceOptions {
  int frames = 30;               // stereo frames
  double frame_period_s = 0.1;   // s between frames (the tracker's ≈10 fps)
  double robot_speed = 0.3;      // m/s toward the target
  double stop_distance_m = 0.5;  // m, the robot stops this far before the target
  geometry::MotorAngles angles = geometry::kStandardHeadAngles;  // head angles during the drive
  std::string validate() const;
};

struct SequenceFrame {
  int index = 0;
  head::StereoFrame frame;
  SceneTruth truth;  // boxes, robot pose, objects in this frame's Σr
  int target = -1;   // the litter object driven toward
};

// Runs the sequence, calling `on_frame` for every frame in order. The scene's pedestrians are
// re-routed to cross the line of sight to the target during the sequence. Throws
// osr::InvalidOptions on invalid options or angles beyond the motor limits.
void run_sequence(Scene scene, const geometry::HeadGeometry& head, const SequenceOptions& options,
                  std::uint64_t seed, const std::function<void(const SequenceFrame&)>& on_frame);

}  // namespace osr::sim
