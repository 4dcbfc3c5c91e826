#pragma once
// The three stepping motors of the head: pulse counts → pan α, tilt β, roll γ (Eq. 2).
// There are no encoders; angles are known by counting the pulses sent (chapter §2.2).

#include <cstdint>
#include <string>

#include "osr/geometry/transform.hpp"

namespace osr::geometry {

// One stepping motor and its gearing.
struct MotorAxis {
  double steps_per_revolution = 200.0;  // full steps of the motor shaft per turn (1.8° motor)
  double microsteps = 16.0;             // pulses per full step sent by the driver
  double gear_ratio = 10.0;             // motor turns per turn of the head axis
  std::int64_t zero_pulses = 0;         // pulse count at which the head angle is zero
  int direction = 1;                    // +1 or −1: sign between pulses and the head angle
  double min_angle = -3.14159;          // rad, mechanical limit (inclusive)
  double max_angle = 3.14159;           // rad, mechanical limit (inclusive)

  // Head-axis angle of one pulse, rad.
  double radians_per_pulse() const;
  // angle = direction × (pulses − zero) × step angle / gear ratio (ALGORITHMS.md §1.1).
  double angle_from_pulses(std::int64_t pulses) const;
  // The pulse count whose angle is nearest `angle` (rad).
  std::int64_t pulses_from_angle(double angle) const;
  // Empty when valid, otherwise what is wrong ("gear_ratio must be > 0").
  std::string validate() const;
};

// Head angles, rad: α pan about z, β tilt about y (positive = nose down), γ roll about x.
struct MotorAngles {
  double alpha = 0.0;
  double beta = 0.0;
  double gamma = 0.0;
};

// Pulse counts of the three motors.
struct MotorPulses {
  std::int64_t pan = 0;
  std::int64_t tilt = 0;
  std::int64_t roll = 0;
};

// The head's mechanism: three motors and where the rotation centre sits on the robot.
struct HeadKinematics {
  MotorAxis pan;
  MotorAxis tilt;
  MotorAxis roll;
  // p^r_l at zero angles: the rotation centre of the three axes in Σr, metres.
  Eigen::Vector3d pivot_in_robot{0.0, 0.0, 0.40};
  // Offset of the LRF's optical centre from the rotation centre, in Σl, metres. Zero is the
  // chapter's model (Eq. 1–4: the LRF turns about its own origin).
  Eigen::Vector3d lrf_from_pivot_offset{0.0, 0.0, 0.0};

  MotorAngles angles_from_pulses(const MotorPulses& pulses) const;
  MotorPulses pulses_from_angles(const MotorAngles& angles) const;
  // True when every angle lies within its motor's limits.
  bool within_limits(const MotorAngles& angles) const;
  // H^r_l for the given head angles: R = R_Z(α)R_Y(β)R_X(γ) (Eq. 2), p = pivot + R·offset.
  Transform robot_from_lrf(const MotorAngles& angles) const;
  std::string validate() const;
};

}  // namespace osr::geometry
