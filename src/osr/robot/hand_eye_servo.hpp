#pragma once
// The hand-eye servo of ALGORITHMS.md §10.2–10.3: centre the target in the hand-eye image
// (x_t → 0) with a proportional law, and turn the wrist θ_hr5 → θ_h, the bottle's yaw, using
// its 180° symmetry.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "osr/robot/arm_kinematics.hpp"

namespace osr::robot {

// The angle ≡ `target` (mod `period`) nearest `current` that lies in [min, max]; nullopt when
// no equivalent lies in the range. A bottle is symmetric mod π: period = π.
std::optional<double> nearest_equivalent_angle(double target, double current, double period,
                                               double min, double max);

struct HandEyeServoOptions {
  double gain_per_s = 4.0;       // λ: x_t decays as exp(−λ t)
  double roll_gain_per_s = 4.0;  // k: θ_hr5 − θ_h decays as exp(−k t)
  double tolerance_px = 2.0;     // |x_t| below this is centred
  double roll_tolerance_rad = 2.0 * 3.14159265358979323846 / 180.0;
  double step_s = 0.05;  // one servo step (the hand-eye frame period)
  std::string validate() const;
};

// One servo step's input: where the target is in the hand-eye image and how far below it is.
struct ServoInput {
  double x_t_px = 0.0;     // target's horizontal image offset from the principal point, px
  double depth_m = 0.3;    // camera → target along the optical axis, m (> 0)
  double target_roll = 0;  // θ_h, rad: the roll that fits the bottle (roll_for_object_yaw)
};

struct ServoStep {
  HandTarget target;     // the next hand target (give it to inverse_kinematics)
  bool centred = false;  // |x_t| and |θ_hr5 − θ_h| within tolerance: descend and close
};

// From the current joints and the image measurement, the hand target one step later: the
// grasp point moves along the camera's x axis (in Σr) by −λ·dt·x_t·depth/f_x, the roll by
// −k·dt·(θ_hr5 − θ_h); the pitch stays. Throws InvalidOptions on invalid options.
ServoStep hand_eye_servo_step(const ArmConfig& arm, const ArmJoints& q, const ServoInput& in,
                              const HandEyeServoOptions& options = {});

}  // namespace osr::robot
