#include "osr/geometry/head_kinematics.hpp"

#include <cmath>
#include <numbers>

#include "osr/geometry/rotation.hpp"

namespace osr::geometry {

double MotorAxis::radians_per_pulse() const {
  return 2.0 * std::numbers::pi / (steps_per_revolution * microsteps * gear_ratio);
}

double MotorAxis::angle_from_pulses(std::int64_t pulses) const {
  return direction * static_cast<double>(pulses - zero_pulses) * radians_per_pulse();
}

std::int64_t MotorAxis::pulses_from_angle(double angle) const {
  return zero_pulses + std::llround(angle / (direction * radians_per_pulse()));
}

std::string MotorAxis::validate() const {
  if (!(steps_per_revolution > 0)) return "steps_per_revolution must be > 0";
  if (!(microsteps >= 1)) return "microsteps must be >= 1";
  if (!(gear_ratio > 0)) return "gear_ratio must be > 0";
  if (direction != 1 && direction != -1) return "direction must be 1 or -1";
  if (!(min_angle < max_angle)) return "min_angle must be < max_angle";
  return {};
}

MotorAngles HeadKinematics::angles_from_pulses(const MotorPulses& pulses) const {
  return {pan.angle_from_pulses(pulses.pan), tilt.angle_from_pulses(pulses.tilt),
          roll.angle_from_pulses(pulses.roll)};
}

MotorPulses HeadKinematics::pulses_from_angles(const MotorAngles& angles) const {
  return {pan.pulses_from_angle(angles.alpha), tilt.pulses_from_angle(angles.beta),
          roll.pulses_from_angle(angles.gamma)};
}

bool HeadKinematics::within_limits(const MotorAngles& a) const {
  auto inside = [](const MotorAxis& m, double x) { return x >= m.min_angle && x <= m.max_angle; };
  return inside(pan, a.alpha) && inside(tilt, a.beta) && inside(roll, a.gamma);
}

Transform HeadKinematics::robot_from_lrf(const MotorAngles& angles) const {
  const Eigen::Matrix3d r = rotation_zyx(angles.alpha, angles.beta, angles.gamma);
  return make_transform(r, pivot_in_robot + r * lrf_from_pivot_offset);
}

std::string HeadKinematics::validate() const {
  for (const auto& [name, axis] : {std::pair{"pan", &pan}, {"tilt", &tilt}, {"roll", &roll}}) {
    if (auto why = axis->validate(); !why.empty()) return std::string(name) + ": " + why;
  }
  if (!pivot_in_robot.allFinite() || !lrf_from_pivot_offset.allFinite())
    return "pivot and offset must be finite";
  return {};
}

}  // namespace osr::geometry
