#pragma once
// The simulated OSR-02 body: robot::RobotBody over the simulated street, sharing the clock and
// the scene of a SimulatedHead (one clock for both; every motion advances it). The base is a
// differential drive with wheel slip and a seeded odometry drift and moves the head's
// world_from_robot; the arms move at their joint speeds; the hand-eye cameras are rendered by
// the camera renderer; a grasp holds only when the claws' position, yaw and opening fit the
// object (docs/robot.md); a held object travels with the hand and leaves the street in a bin.

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "osr/robot/robot_body.hpp"
#include "osr/sim/camera_renderer.hpp"
#include "osr/sim/simulated_head.hpp"

namespace osr::sim {

struct SimulatedRobotOptions {
  double slip_sigma = 0.03;         // white wheel-speed noise on the ground, fraction per step
  double wheel_bias_sigma = 0.004;  // per-wheel constant scale error (seeded): odometry drift
  double step_s = 0.01;             // s, integration step of the base
  // The grasp (docs/robot.md): what a closing hand tolerates.
  double grasp_yaw_tolerance_rad = 15.0 * 3.14159265358979323846 / 180.0;
  double grasp_lateral_fraction = 0.5;  // across the claws, of the local object radius
  double grasp_height_fraction = 0.6;   // along the approach axis, of the local object radius
  double opening_margin_m = 0.005;      // the open claws must clear the object by this
  // Strain gauge: grip force of a held bottle / aluminium can / steel can, and its noise.
  double bottle_grip_n = 4.0, aluminium_can_grip_n = 6.0, steel_can_grip_n = 8.0;
  double strain_noise_n = 0.15;
  CameraOptions hand_eye_camera = hand_eye_defaults();
  // Pedestrians walk around the robot as people do (pedestrian_avoidance.hpp); false: they
  // walk their plain paths, through it.
  bool pedestrians_avoid = true;
  std::uint64_t seed = 1;
  std::string validate() const;
  static CameraOptions hand_eye_defaults();
};

// A litter object that left the street in a bin.
struct CollectedItem {
  int object = -1;  // index into Scene::litter
  robot::Bin bin = robot::Bin::kOther;
  double time_s = 0.0;
};

// A pedestrian's body touching the robot's footprint circle (its centre nearer to Σr's origin
// than the footprint radius + sim::kPedestrianBodyRadiusM), whether the robot moved or not.
struct PedestrianContact {
  int pedestrian = -1;
  double time_s = 0.0;
  double distance_m = 0.0;
  bool robot_moving = false;  // the base, an arm or a hand was moving at the time
};

class SimulatedRobot : public robot::RobotBody {
 public:
  // The robot starts where `head.world_from_robot()` puts it (its odometry frame's origin),
  // arms in their rest posture, hands open. `head` must outlive the robot.
  SimulatedRobot(SimulatedHead& head, const robot::RobotConfig& config = {},
                 const SimulatedRobotOptions& options = {});

  // robot::RobotBody
  const robot::RobotConfig& config() const override { return config_; }
  robot::Pose2d odometry() const override { return odometry_; }
  robot::Duration drive(double v, double omega, robot::Duration duration) override;
  void stop() override;
  robot::ArmJoints arm_joints(robot::Side side) const override { return arm(side).q; }
  std::optional<robot::Duration> move_arm(robot::Side side, const robot::ArmJoints& q) override;
  robot::Duration set_hand_opening(robot::Side side, double opening_m) override;
  double hand_opening(robot::Side side) const override { return arm(side).opening; }
  cv::Mat grab_hand_eye(robot::Side side) override;
  double strain_gauge(robot::Side side) const override;
  bool magnetic(robot::Side side) const override;
  robot::Duration release_into_bin(robot::Side side, robot::Bin bin) override;
  robot::SafetyScan safety_scan() override;

  // --- truth, for tests and eval ------------------------------------------------------
  robot::Pose2d true_pose() const { return world_pose_; }  // Σr in Σw
  const std::vector<CollectedItem>& collected() const { return collected_; }
  std::vector<PedestrianContact> pedestrian_contacts() const;
  // Motions the safety controller halted (RobotConfig::safety_stop_response_s), and for how
  // long in all (s).
  int protective_stops() const { return protective_stops_; }
  double protective_stop_s() const { return protective_stop_s_; }
  std::optional<int> held_object(robot::Side side) const { return arm(side).held; }
  geometry::Transform world_from_hand(robot::Side side) const;
  // The last hand-eye frame of `side` with its per-pixel primitive map (empty before any grab).
  const RenderedImage& last_hand_eye(robot::Side side) const {
    return last_hand_eye_[side == robot::Side::kRight ? 0 : 1];
  }
  // The rest posture the arms start in (hand 0.35 m below and 0.25 m ahead of the shoulder,
  // pointing down; zero joints only if an arm's limits cannot fold that far).
  static robot::ArmJoints rest_posture(const robot::ArmConfig& arm);

 private:
  struct ArmState {
    robot::ArmJoints q{};
    double opening = 0.0;
    std::optional<int> held;
    geometry::Transform hand_from_object = geometry::Transform::Identity();
  };
  ArmState& arm(robot::Side side) { return arms_[side == robot::Side::kRight ? 0 : 1]; }
  const ArmState& arm(robot::Side side) const { return arms_[side == robot::Side::kRight ? 0 : 1]; }
  void step_base(double v_cmd, double omega_cmd, double dt);
  void brake();
  void advance(double seconds, bool moving);  // the clock; a motion halts for people
  bool person_in_safety_field();
  void hold_while_person_near();
  void update_obstacle(bool moving);
  void carry_held(robot::Side side);
  std::optional<int> fitting_object(robot::Side side, double* diameter) const;
  void remove_from_street(int object);
  geometry::Transform world_from_robot() const;

  SimulatedHead& head_;
  robot::RobotConfig config_;
  SimulatedRobotOptions options_;
  std::array<CameraRenderer, 2> hand_eye_;  // right, left
  std::array<ArmState, 2> arms_;
  std::array<RenderedImage, 2> last_hand_eye_;
  robot::Pose2d world_pose_, odometry_;
  double v_ = 0.0, omega_ = 0.0;  // the base's current speeds
  std::array<double, 2> wheel_bias_{};
  mutable std::mt19937_64 rng_;
  std::uint64_t frames_ = 0;
  std::vector<CollectedItem> collected_;
  int protective_stops_ = 0;
  double protective_stop_s_ = 0.0;
  double next_guard_check_s_ = 0.0;  // the safety controller's next look (head clock)
  bool base_halted_ = false;         // the last look saw someone
  bool base_stop_counted_ = false;   // the base's halt is counted once
};

}  // namespace osr::sim
