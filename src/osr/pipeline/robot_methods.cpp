#include "osr/pipeline/robot_methods.hpp"

#include <cmath>
#include <numbers>

#include "osr/core/error.hpp"
#include "osr/robot/arm_kinematics.hpp"
#include "osr/robot/grasp_sort_safety.hpp"

namespace osr::pipeline {

vision::ProposalOptions GraspSequenceOptions::hand_eye_proposals() {
  vision::ProposalOptions p;
  p.max_side_fraction = 0.95;
  return p;
}

std::string GraspSequenceOptions::validate() const {
  if (!(max_servo_shift_m >= 0)) return "max_servo_shift_m must be >= 0";
  if (!(max_slice_s > 0)) return "max_slice_s must be > 0";
  if (!(hover_m > 0)) return "hover_m must be > 0";
  if (!(min_hover_clearance_m >= 0)) return "min_hover_clearance_m must be >= 0";
  if (max_servo_steps < 0) return "max_servo_steps must be >= 0";
  if (!(grip_margin_m >= 0)) return "grip_margin_m must be >= 0";
  if (!(standing_grip_fraction > 0 && standing_grip_fraction < 1))
    return "standing_grip_fraction must lie in (0, 1)";
  if (std::string bad = servo.validate(); !bad.empty()) return "servo: " + bad;
  if (std::string bad = proposals.validate(); !bad.empty()) return "proposals: " + bad;
  return {};
}

ApproachLaw approach_law(const robot::RobotConfig& config, const robot::ApproachOptions& options) {
  auto controller = std::make_shared<robot::ApproachController>(config, options);
  const Eigen::Vector2d grasp = config.grasp_position;
  return [controller, grasp](const Eigen::Vector2d& target, const Eigen::Vector2d& goal) {
    // The controller brings the target to the grasp position; a goal short of it is the same
    // law on the target shifted by the difference.
    const robot::ApproachCommand c = controller->command(target + (grasp - goal));
    return DriveCommand{c.v_m_s, c.omega_rad_s, c.arrived};
  };
}

PersonCheck person_check() {
  return [](const robot::SafetyScan& scan, const robot::RobotConfig& config) {
    return robot::safety_stop(config, scan);
  };
}

std::optional<double> hand_eye_offset(const cv::Mat& bgr, const geometry::CameraIntrinsics& k,
                                      const vision::ProposalOptions& proposals) {
  if (bgr.empty()) return std::nullopt;
  std::optional<double> best;
  double best_d = 1e18;
  for (const cv::Rect& r : vision::litter_proposals(bgr, proposals)) {
    if (r.area() < 0.01 * bgr.total()) continue;  // specks of the ground
    const double cx = r.x + r.width / 2.0, cy = r.y + r.height / 2.0;
    const double d = std::hypot(cx - k.cx, cy - k.cy);
    if (d < best_d) best_d = d, best = cx - k.cx;
  }
  return best;
}

GraspSequence hand_eye_grasp(const GraspSequenceOptions& options) {
  require_valid(options, "hand_eye_grasp");
  return [o = options](robot::RobotBody& body, const cloud::BottlePosture& target,
                       const SafetyGate& gate) -> GraspResult {
    const robot::Side side = robot::Side::kRight;
    const robot::ArmConfig& arm = body.config().arm(side);
    GraspResult result;
    // Joint-space slices of at most max_slice_s each, the safety gate before every one: a
    // person walking in stops the arm within a slice.
    auto move = [&](const robot::HandTarget& t) {
      const robot::ArmSolution s = robot::inverse_kinematics(arm, t);
      if (!s.ok()) return false;
      const robot::ArmJoints from = body.arm_joints(side);
      const int slices = std::max(
          1, static_cast<int>(std::ceil(robot::move_seconds(arm, from, s.q) / o.max_slice_s)));
      for (int k = 1; k <= slices; ++k) {
        robot::ArmJoints q;
        for (std::size_t j = 0; j < q.size(); ++j) q[j] = from[j] + (s.q[j] - from[j]) * k / slices;
        if (!gate() || !body.move_arm(side, q)) return false;
      }
      return true;
    };
    // 1. Pre-position above the measured centre, the wrist turned to the item's yaw; lower
    // (in 1 cm steps) where the arm does not reach hover_m above it, down to the clearance.
    robot::HandTarget above;
    const double top = target.standing ? target.length : target.center.z() + target.radius;
    robot::ArmSolution first;
    for (double h = o.hover_m; !first.ok(); h -= 0.01) {
      above.position = target.center + Eigen::Vector3d(0, 0, h);
      if (above.position.z() < top + o.min_hover_clearance_m) return result;
      first = robot::inverse_kinematics(arm, above);
    }
    const double hover_m = above.position.z() - target.center.z();
    double roll = body.arm_joints(side)[4];
    if (!target.standing && std::isfinite(target.yaw))
      if (auto r = robot::roll_for_object_yaw(arm, first.q[0], target.yaw, roll)) roll = *r;
    above.roll_rad = roll;
    if (!gate()) return result;
    body.set_hand_opening(side,
                          std::min(arm.hand_max_opening_m, 2 * target.radius + o.grip_margin_m));
    if (!move(above)) return result;
    // 2–4. Servo x_t → 0 in the hand-eye image and θ_hr5 → θ_h.
    const double depth = hover_m + arm.hand_eye.hand_from_camera.translation().z() * -1.0;
    for (int i = 0; i < o.max_servo_steps; ++i) {
      result.hand_eye = body.grab_hand_eye(side);
      const auto x_t = hand_eye_offset(result.hand_eye, arm.hand_eye.intrinsics, o.proposals);
      if (!x_t) break;  // nothing seen: trust the LRF's measurement
      const robot::ServoStep step =
          robot::hand_eye_servo_step(arm, body.arm_joints(side), {*x_t, depth, roll}, o.servo);
      if (step.centred) break;
      const Eigen::Vector3d shift = step.target.position - above.position;
      if (shift.head<2>().norm() > o.max_servo_shift_m) break;  // trust the LRF from here
      if (!move(step.target)) break;
    }
    // 5. Down to the grasp height and close.
    robot::HandTarget down;
    const robot::HandPose hand = robot::forward_kinematics(arm, body.arm_joints(side));
    down.position = hand.position;
    down.position.z() = target.standing ? o.standing_grip_fraction * target.length
                                        : std::max(target.radius, target.center.z());
    down.roll_rad = body.arm_joints(side)[4];
    if (!move(down)) return result;
    if (!gate()) return result;
    body.set_hand_opening(side, arm.hand_min_opening_m);
    result.reached = true;
    // Lift with whatever the claws hold.
    robot::HandTarget up = down;
    up.position.z() = above.position.z();  // back up to the hover height
    move(up);
    return result;
  };
}

}  // namespace osr::pipeline
