#pragma once
// Running control (ALGORITHMS.md §9.2, our law): from the target's position in Σr, the forward
// speed v and turn rate ω that bring it to the right hand's grasp position p_g:
//   e = atan2(y_t − y_g, x_t)                    (heading error)
//   ω = sat(K_ω·e)
//   v = sat(K_v·(x_t − x_g))·max(0, cos e), and |v| ≤ √(2·a·|x_t − x_g|) so the base can stop
// It stops when |p_t − p_g| < tol_p and |e| < tol_ψ.

#include <Eigen/Core>
#include <string>

#include "osr/robot/robot_config.hpp"

namespace osr::robot {

struct ApproachOptions {
  double k_v_per_s = 1.0;                                               // K_v, (m/s) per m
  double k_omega_per_s = 1.5;                                           // K_ω, (rad/s) per rad
  double tolerance_m = 0.025;                                           // tol_p
  double heading_tolerance_rad = 3.0 * 3.14159265358979323846 / 180.0;  // tol_ψ
  std::string validate() const;
};

struct ApproachCommand {
  double v_m_s = 0.0, omega_rad_s = 0.0;
  double position_error_m = 0.0;   // |p_t − p_g|
  double heading_error_rad = 0.0;  // e
  bool arrived = false;            // within both tolerances: v = ω = 0
};

class ApproachController {
 public:
  // Throws InvalidOptions when the config or the options are invalid.
  ApproachController(const RobotConfig& config, const ApproachOptions& options = {});

  // The command for the target at `target_in_robot` (Σr, m).
  ApproachCommand command(const Eigen::Vector2d& target_in_robot) const;

  const ApproachOptions& options() const { return options_; }

 private:
  BaseConfig base_;
  Eigen::Vector2d grasp_;
  ApproachOptions options_;
};

}  // namespace osr::robot
