#pragma once
// The one seam between the pipeline and the OSR-02's body (DESIGN.md), as head::SensorHead is
// for the head: the simulation (sim::SimulatedRobot) and a real robot implement RobotBody, so
// the pipeline never knows which it drives. The base drives and counts odometry; each of the
// two 5-DOF arms moves at its joint speeds, opens and closes its 1-DOF hand, and carries a
// hand-eye camera, a strain gauge and a magnetic sensor in its claws (ALGORITHMS.md §10.1);
// a low safety scanner watches for people around the robot.
//
// Time: the body shares the head's clock (a simulation advances one clock for both); every
// call that moves something returns when the motion has ended, with the time it took.

#include <chrono>
#include <opencv2/core.hpp>
#include <optional>

#include "osr/robot/grasp_sort_safety.hpp"
#include "osr/robot/pose2d.hpp"
#include "osr/robot/robot_config.hpp"
#include "osr/robot/robot_types.hpp"

namespace osr::robot {

using Duration = std::chrono::nanoseconds;  // the same clock as head::Duration

// Pose2d (pose2d.hpp), Side, Bin, ArmJoints (robot_types.hpp) and SafetyScan
// (grasp_sort_safety.hpp) are the vocabulary of this interface.

class RobotBody {
 public:
  virtual ~RobotBody() = default;

  virtual const RobotConfig& config() const = 0;

  // --- base -----------------------------------------------------------------------------
  // Σr in the odometry frame, as integrated from the wheels (it drifts; only a simulation
  // knows the truth).
  virtual Pose2d odometry() const = 0;
  // Drives at forward speed v (m/s) and turn rate omega (rad/s), clamped to the configured
  // limits and accelerations, for `duration`; the base stops at the end unless the next call
  // continues. Returns the time it took.
  virtual Duration drive(double v, double omega, Duration duration) = 0;
  virtual void stop() = 0;

  // --- arms -----------------------------------------------------------------------------
  virtual ArmJoints arm_joints(Side side) const = 0;
  // Moves the arm to `q` at the configured joint speeds and returns the time it took; nullopt
  // (and no motion) when q leaves a joint's limits.
  virtual std::optional<Duration> move_arm(Side side, const ArmJoints& q) = 0;
  // Opens the hand to `opening_m` (claw tip distance, m), clamped to the hand's range; closing
  // stops on whatever the claws hold. Returns the time it took.
  virtual Duration set_hand_opening(Side side, double opening_m) = 0;
  virtual double hand_opening(Side side) const = 0;

  // --- sensors in the hands -------------------------------------------------------------
  virtual cv::Mat grab_hand_eye(Side side) = 0;      // CV_8UC3 BGR, RobotConfig's hand camera
  virtual double strain_gauge(Side side) const = 0;  // grip force signal, N
  virtual bool magnetic(Side side) const = 0;        // the claws' magnetic sensor fires
  // Opens the hand over the bin (moving the arm there and back); returns the time it took.
  virtual Duration release_into_bin(Side side, Bin bin) = 0;

  // --- safety ---------------------------------------------------------------------------
  virtual SafetyScan safety_scan() = 0;
};

}  // namespace osr::robot
