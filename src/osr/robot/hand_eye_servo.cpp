#include "osr/robot/hand_eye_servo.hpp"

#include <cmath>

#include "osr/core/error.hpp"

namespace osr::robot {

std::optional<double> nearest_equivalent_angle(double target, double current, double period,
                                               double min, double max) {
  OSR_CHECK(period > 0 && std::isfinite(period), "period must be > 0");
  if (!std::isfinite(target) || !std::isfinite(current) || !(min <= max)) return std::nullopt;
  // The equivalent nearest `current`, then its neighbours one period either side, so the
  // nearest one inside [min, max] is among them or none is.
  const double k = std::round((current - target) / period);
  std::optional<double> best;
  for (double dk = -2; dk <= 2; ++dk) {
    const double a = target + (k + dk) * period;
    if (a < min || a > max) continue;
    if (!best || std::abs(a - current) < std::abs(*best - current)) best = a;
  }
  if (best) return best;
  // `current` far outside the range: the equivalent nearest the range's nearer end.
  const double anchor = current < min ? min : max;
  const double a = target + std::ceil((min - target) / period) * period;
  if (a > max) return std::nullopt;
  const double b = target + std::floor((max - target) / period) * period;
  return std::abs(a - anchor) <= std::abs(b - anchor) ? a : b;
}

std::string HandEyeServoOptions::validate() const {
  for (double v : {gain_per_s, roll_gain_per_s, tolerance_px, roll_tolerance_rad, step_s})
    if (!(std::isfinite(v) && v > 0)) return "every gain, tolerance and step_s must be > 0";
  return {};
}

ServoStep hand_eye_servo_step(const ArmConfig& arm, const ArmJoints& q, const ServoInput& in,
                              const HandEyeServoOptions& options) {
  require_valid(options, "hand_eye_servo_step");
  OSR_CHECK(std::isfinite(in.x_t_px) && in.depth_m > 0, "x_t must be finite and depth > 0");
  const HandPose hand = forward_kinematics(arm, q);
  const Eigen::Matrix3d robot_from_camera = hand.rotation * arm.hand_eye.hand_from_camera.linear();
  // Exact discrete exponential decay over one step: x_t(t + dt) = x_t·exp(−λ·dt).
  const double shrink = 1.0 - std::exp(-options.gain_per_s * options.step_s);
  const double roll_shrink = 1.0 - std::exp(-options.roll_gain_per_s * options.step_s);
  const double lateral_m = in.x_t_px * in.depth_m / arm.hand_eye.intrinsics.fx();
  ServoStep out;
  out.target.position = hand.position + robot_from_camera.col(0) * (shrink * lateral_m);
  out.target.pitch_rad = hand.pitch_rad;
  out.target.roll_rad = q[4] + roll_shrink * (in.target_roll - q[4]);
  out.centred = std::abs(in.x_t_px) < options.tolerance_px &&
                std::abs(q[4] - in.target_roll) < options.roll_tolerance_rad;
  return out;
}

}  // namespace osr::robot
