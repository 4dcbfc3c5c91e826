#pragma once
// The grasp's arm postures (ALGORITHMS.md §10.3 steps 1 and 5): pre-position the hand above the
// measured object pointing down, the grip axis along the object (mod 180°), the claws open
// wider than it; after the hand-eye servo, descend straight down to the grasp height (the
// object's axis: floor + radius for a lying bottle).

#include <Eigen/Core>
#include <optional>
#include <string>

#include "osr/robot/arm_kinematics.hpp"

namespace osr::robot {

struct GraspPlanOptions {
  double hover_m = 0.25;        // grasp point above the object's axis while servoing
  double open_margin_m = 0.02;  // claws opened this much wider than the object
  std::string validate() const;
};

struct GraspPlan {
  ReachStatus status = ReachStatus::kOutOfReach;  // of the hover or the grasp posture
  ArmJoints hover{};                              // above the object, roll fitted to its yaw
  ArmJoints grasp{};                              // at the object's axis height, same roll
  double roll_rad = 0.0;                          // θ_h: the roll that fits the object's yaw
  double opening_m = 0.0;                         // open the hand to this before descending
  bool ok() const { return status == ReachStatus::kOk; }
};

// `centre_in_robot`: the object's axis midpoint (Σr); `yaw_in_robot`: its axis yaw (any value
// for a standing one); `diameter_m`: across the claws. The roll is the equivalent nearest
// `current_roll`. Throws InvalidOptions on invalid options.
GraspPlan plan_grasp(const ArmConfig& arm, const Eigen::Vector3d& centre_in_robot,
                     double yaw_in_robot, double diameter_m, double current_roll,
                     const GraspPlanOptions& options = {});

// The joints that lower the hand from `q` straight down to grasp point height `z` (Σr),
// keeping its pitch and roll; nullopt (with no clamping) when that is out of reach.
std::optional<ArmJoints> descend_to(const ArmConfig& arm, const ArmJoints& q, double z);

}  // namespace osr::robot
