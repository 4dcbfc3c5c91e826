#include "osr/robot/approach_controller.hpp"

#include <algorithm>
#include <cmath>

#include "osr/core/error.hpp"

namespace osr::robot {

std::string ApproachOptions::validate() const {
  for (double v : {k_v_per_s, k_omega_per_s, tolerance_m, heading_tolerance_rad})
    if (!(std::isfinite(v) && v > 0)) return "every gain and tolerance must be > 0";
  return {};
}

namespace {
const RobotConfig& valid(const RobotConfig& config, const ApproachOptions& options) {
  require_valid(options, "ApproachController");
  require_valid(config, "ApproachController: config");
  return config;
}
}  // namespace

ApproachController::ApproachController(const RobotConfig& config, const ApproachOptions& options)
    : base_(valid(config, options).base), grasp_(config.grasp_position), options_(options) {}

ApproachCommand ApproachController::command(const Eigen::Vector2d& p) const {
  OSR_CHECK(p.allFinite(), "the target must be finite");
  ApproachCommand out;
  const double dx = p.x() - grasp_.x();
  out.position_error_m = (p - grasp_).norm();
  out.heading_error_rad = std::atan2(p.y() - grasp_.y(), p.x());
  if (out.position_error_m < options_.tolerance_m &&
      std::abs(out.heading_error_rad) < options_.heading_tolerance_rad) {
    out.arrived = true;
    return out;
  }
  const double e = out.heading_error_rad;
  out.omega_rad_s =
      std::clamp(options_.k_omega_per_s * e, -base_.max_turn_rad_s, base_.max_turn_rad_s);
  // A turn-rate cap that the base can stop from within the remaining heading error.
  const double omega_stop = std::sqrt(2.0 * base_.max_turn_accel_rad_s2 * std::abs(e));
  out.omega_rad_s = std::clamp(out.omega_rad_s, -omega_stop, omega_stop);
  const double v_stop = std::sqrt(2.0 * base_.max_accel_m_s2 * std::abs(dx));
  const double v_max = std::min(base_.max_speed_m_s, v_stop);
  out.v_m_s = std::clamp(options_.k_v_per_s * dx, -v_max, v_max) * std::max(0.0, std::cos(e));
  return out;
}

}  // namespace osr::robot
