#include "osr/robot/grasp_plan.hpp"

#include <algorithm>
#include <cmath>

#include "osr/core/error.hpp"

namespace osr::robot {

std::string GraspPlanOptions::validate() const {
  if (!(std::isfinite(hover_m) && hover_m >= 0)) return "hover_m must be >= 0";
  if (!(std::isfinite(open_margin_m) && open_margin_m >= 0)) return "open_margin_m must be >= 0";
  return {};
}

GraspPlan plan_grasp(const ArmConfig& arm, const Eigen::Vector3d& centre, double yaw,
                     double diameter_m, double current_roll, const GraspPlanOptions& options) {
  require_valid(options, "plan_grasp");
  GraspPlan plan;
  if (!centre.allFinite() || !std::isfinite(yaw) || !(diameter_m > 0)) return plan;
  const Eigen::Vector3d above = centre + Eigen::Vector3d(0, 0, options.hover_m);
  // The roll follows the shoulder yaw of the hover posture (the same for the grasp: the
  // descent is vertical, so the yaw to the target does not change).
  const ArmSolution probe = inverse_kinematics(arm, {above});
  if (!probe.ok()) {
    plan.status = probe.status;
    return plan;
  }
  const std::optional<double> roll = roll_for_object_yaw(arm, probe.q[0], yaw, current_roll);
  if (!roll) {
    plan.status = ReachStatus::kJointLimits;
    return plan;
  }
  plan.roll_rad = *roll;
  const ArmSolution hover = inverse_kinematics(arm, {above, M_PI / 2, *roll});
  const ArmSolution grasp = inverse_kinematics(arm, {centre, M_PI / 2, *roll});
  plan.status = !hover.ok() ? hover.status : grasp.status;
  plan.hover = hover.q;
  plan.grasp = grasp.q;
  plan.opening_m = std::min(diameter_m + options.open_margin_m, arm.hand_max_opening_m);
  if (diameter_m >= arm.hand_max_opening_m) plan.status = ReachStatus::kOutOfReach;
  return plan;
}

std::optional<ArmJoints> descend_to(const ArmConfig& arm, const ArmJoints& q, double z) {
  HandPose hand = forward_kinematics(arm, q);
  hand.position.z() = z;
  const ArmSolution s = inverse_kinematics(arm, {hand.position, hand.pitch_rad, q[4]});
  if (!s.ok()) return std::nullopt;
  return s.q;
}

}  // namespace osr::robot
