#include "osr/sim/simulated_robot.hpp"

#include <algorithm>
#include <cmath>

#include "osr/core/error.hpp"
#include "osr/robot/arm_kinematics.hpp"
#include "osr/robot/grasp_sort_safety.hpp"
#include "osr/sim/detail/appearance.hpp"
#include "osr/sim/pedestrian_avoidance.hpp"
#include "osr/sim/ray_cast.hpp"

namespace osr::sim {
namespace {

using robot::Side;

constexpr int kSteelCanKind = kBottleKinds + 1;  // litter_catalog(): 12 aluminium, 13 steel
constexpr double kMotionStepS = 0.05;            // arm and hand motions advance in these steps
constexpr double kMaxProtectiveHoldS = 60.0;     // a halted motion waits at most this long
constexpr double kPointingDownCos = 0.94;        // ≈ 20°: the hand must point down to grasp

robot::Duration robot_duration(double s) {
  return std::chrono::duration_cast<robot::Duration>(std::chrono::duration<double>(s));
}

bool positive(double v) { return std::isfinite(v) && v > 0; }

const robot::RobotConfig& valid(const robot::RobotConfig& config,
                                const SimulatedRobotOptions& options) {
  require_valid(options, "SimulatedRobot");
  require_valid(config, "SimulatedRobot: config");
  return config;
}

robot::Pose2d planar_pose(const geometry::Transform& world_from_robot) {
  const Eigen::Matrix3d r = world_from_robot.linear();
  return {world_from_robot.translation().x(), world_from_robot.translation().y(),
          std::atan2(r(1, 0), r(0, 0))};
}

// Integrates a unicycle over dt at (v, omega) with the midpoint heading.
void integrate(robot::Pose2d& p, double v, double omega, double dt) {
  const double mid = p.theta + 0.5 * omega * dt;
  p.x += v * dt * std::cos(mid);
  p.y += v * dt * std::sin(mid);
  p.theta = robot::wrap_angle(p.theta + omega * dt);
}

}  // namespace

CameraOptions SimulatedRobotOptions::hand_eye_defaults() {
  CameraOptions o;
  o.threads = 2;
  return o;
}

std::string SimulatedRobotOptions::validate() const {
  if (!(slip_sigma >= 0) || !(wheel_bias_sigma >= 0) || !std::isfinite(slip_sigma) ||
      !std::isfinite(wheel_bias_sigma))
    return "slip_sigma and wheel_bias_sigma must be >= 0";
  if (!positive(step_s) || step_s > 0.1) return "step_s must be in (0, 0.1] s";
  for (double v : {grasp_yaw_tolerance_rad, grasp_lateral_fraction, grasp_height_fraction,
                   bottle_grip_n, aluminium_can_grip_n, steel_can_grip_n})
    if (!positive(v)) return "grasp tolerances and grip forces must be > 0";
  if (!(opening_margin_m >= 0) || !(strain_noise_n >= 0))
    return "opening_margin_m and strain_noise_n must be >= 0";
  if (auto why = hand_eye_camera.validate(); !why.empty()) return "hand_eye_camera: " + why;
  return {};
}

robot::ArmJoints SimulatedRobot::rest_posture(const robot::ArmConfig& arm) {
  // Pointing down, the wrist lies 0.12 m above the grasp point; 0.15 m ahead of the shoulder
  // it was 0.14 m from the shoulder pitch joint, which needs the elbow folded 160° (limit
  // 150°). Here it is 0.27 m away: the elbow folds 138°, the upper arm stays level.
  const robot::HandTarget rest{arm.shoulder_in_robot + Eigen::Vector3d(0.25, 0.0, -0.35)};
  const robot::ArmSolution s = robot::inverse_kinematics(arm, rest);
  return s.ok() ? s.q : robot::ArmJoints{};
}

SimulatedRobot::SimulatedRobot(SimulatedHead& head, const robot::RobotConfig& config,
                               const SimulatedRobotOptions& options)
    : head_(head),
      config_(valid(config, options)),
      options_(options),
      hand_eye_{CameraRenderer(config.right_arm.hand_eye.intrinsics, options.hand_eye_camera),
                CameraRenderer(config.left_arm.hand_eye.intrinsics, options.hand_eye_camera)},
      world_pose_(planar_pose(head.world_from_robot())),
      rng_(detail::mix64(options.seed * 0x5851F42D4C957F2DULL + 7)) {
  for (Side side : {Side::kRight, Side::kLeft}) {
    arm(side).q = rest_posture(config_.arm(side));
    arm(side).opening = config_.arm(side).hand_max_opening_m;
  }
  std::normal_distribution<double> bias(0.0, options_.wheel_bias_sigma);
  wheel_bias_ = {bias(rng_), bias(rng_)};
  Obstacle body;
  body.centre = {world_pose_.x, world_pose_.y};
  body.radius = config_.base.footprint_radius_m;
  body.avoided = options_.pedestrians_avoid;
  head_.scene().obstacle = body;
}

void SimulatedRobot::update_obstacle(bool moving) {
  Obstacle& o = *head_.scene().obstacle;
  o.centre = {world_pose_.x, world_pose_.y};
  o.moving = moving;
}

std::vector<PedestrianContact> SimulatedRobot::pedestrian_contacts() const {
  std::vector<PedestrianContact> out;
  for (const ObstacleContact& c : head_.scene().contacts)
    out.push_back({c.pedestrian, c.time_s, c.distance_m, c.obstacle_moving});
  return out;
}

geometry::Transform SimulatedRobot::world_from_robot() const {
  geometry::Transform t = geometry::Transform::Identity();
  t.linear() = Eigen::AngleAxisd(world_pose_.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() =
      Eigen::Vector3d(world_pose_.x, world_pose_.y, head_.world_from_robot().translation().z());
  return t;
}

geometry::Transform SimulatedRobot::world_from_hand(Side side) const {
  return world_from_robot() *
         robot::forward_kinematics(config_.arm(side), arm(side).q).robot_from_hand();
}

// The safety controller's look, at most once per response time: anything within the safety
// distance of a scanner.
bool SimulatedRobot::person_in_safety_field() {
  const double period = config_.safety_stop_response_s;
  if (!(period > 0)) return false;
  const double now = head::to_seconds(head_.now());
  if (now + 1e-9 < next_guard_check_s_) return base_halted_;
  next_guard_check_s_ = now + period;
  base_halted_ = robot::safety_stop(config_, safety_scan());
  return base_halted_;
}

// A halted arm or hand waits, standing, until the field is clear (at most kMaxProtectiveHoldS).
void SimulatedRobot::hold_while_person_near() {
  if (!person_in_safety_field()) return;
  ++protective_stops_;
  update_obstacle(false);
  for (double held = 0.0; held < kMaxProtectiveHoldS && person_in_safety_field();) {
    const double dt = std::max(config_.safety_stop_response_s, kMotionStepS);
    head_.wait(robot_duration(dt));
    head_.scene().set_time(head::to_seconds(head_.now()));
    held += dt;
    protective_stop_s_ += dt;
  }
}

void SimulatedRobot::advance(double seconds, bool moving) {
  while (seconds > 0) {
    if (moving) hold_while_person_near();
    const double dt = std::min(seconds, kMotionStepS);
    update_obstacle(moving);
    head_.wait(robot_duration(dt));
    head_.scene().set_time(head::to_seconds(head_.now()));
    seconds -= dt;
  }
  update_obstacle(false);
}

void SimulatedRobot::step_base(double v_cmd, double omega_cmd, double dt) {
  const robot::BaseConfig& b = config_.base;
  // The safety controller brakes the base at once while someone is in the field.
  const bool commanded = v_cmd != 0.0 || omega_cmd != 0.0;
  if (commanded && person_in_safety_field()) {
    if (!base_stop_counted_) ++protective_stops_;
    base_stop_counted_ = true;
    protective_stop_s_ += dt;
    v_cmd = omega_cmd = 0.0;
  } else if (commanded) {
    base_stop_counted_ = false;
  }
  v_cmd = std::clamp(v_cmd, -b.max_speed_m_s, b.max_speed_m_s);
  omega_cmd = std::clamp(omega_cmd, -b.max_turn_rad_s, b.max_turn_rad_s);
  v_ += std::clamp(v_cmd - v_, -b.max_accel_m_s2 * dt, b.max_accel_m_s2 * dt);
  omega_ +=
      std::clamp(omega_cmd - omega_, -b.max_turn_accel_rad_s2 * dt, b.max_turn_accel_rad_s2 * dt);
  // The encoders count what the wheels turn; the ground moves by that times the wheels' true
  // scale (a constant per-wheel bias) and the slip of the moment.
  const double half = 0.5 * b.wheel_separation_m;
  const double left = v_ - omega_ * half, right = v_ + omega_ * half;
  std::normal_distribution<double> slip(0.0, options_.slip_sigma);
  const double true_left = left * (1.0 + wheel_bias_[0] + slip(rng_));
  const double true_right = right * (1.0 + wheel_bias_[1] + slip(rng_));
  integrate(odometry_, v_, omega_, dt);
  integrate(world_pose_, 0.5 * (true_left + true_right),
            (true_right - true_left) / b.wheel_separation_m, dt);
  head_.set_world_from_robot(world_from_robot());
  for (Side side : {Side::kRight, Side::kLeft}) carry_held(side);
  const bool moving = v_ != 0.0 || omega_ != 0.0;
  update_obstacle(moving);
  head_.wait(robot_duration(dt));
  head_.scene().set_time(head::to_seconds(head_.now()));
  update_obstacle(false);
}

void SimulatedRobot::brake() {
  for (int k = 0; k < 100000 && (v_ != 0.0 || omega_ != 0.0); ++k)
    step_base(0.0, 0.0, options_.step_s);
}

robot::Duration SimulatedRobot::drive(double v, double omega, robot::Duration duration) {
  OSR_CHECK(std::isfinite(v) && std::isfinite(omega), "v and omega must be finite");
  const double seconds = head::to_seconds(duration);
  if (!(seconds > 0)) return robot::Duration(0);
  const int n = std::max(1, static_cast<int>(std::ceil(seconds / options_.step_s - 1e-9)));
  for (int k = 0; k < n; ++k) step_base(v, omega, seconds / n);
  return duration;
}

void SimulatedRobot::stop() { brake(); }

void SimulatedRobot::carry_held(Side side) {
  const ArmState& a = arm(side);
  if (!a.held) return;
  Scene& scene = head_.scene();
  for (auto& p : scene.primitives) {
    if (p.shape != Shape::kRevolution || p.owner != *a.held) continue;
    const geometry::Transform world_from_object = world_from_hand(side) * a.hand_from_object;
    p.world_from_local_rotation = world_from_object.linear();
    p.world_from_local_translation = world_from_object.translation();
    p.update_bound();
    LitterObject& obj = scene.litter[static_cast<std::size_t>(*a.held)];
    obj.base_world = world_from_object.translation();
    obj.axis_world = world_from_object.linear().col(2);
  }
}

std::optional<robot::Duration> SimulatedRobot::move_arm(Side side, const robot::ArmJoints& q) {
  const robot::ArmConfig& cfg = config_.arm(side);
  if (!robot::within_limits(cfg, q)) return std::nullopt;
  brake();
  const double t = robot::move_seconds(cfg, arm(side).q, q);
  advance(t, t > 0);
  arm(side).q = q;
  carry_held(side);
  return robot_duration(t);
}

// The object the closing claws of `side` would hold, with the diameter they close on there.
std::optional<int> SimulatedRobot::fitting_object(Side side, double* diameter) const {
  const geometry::Transform hand = world_from_hand(side);
  const Eigen::Vector3d g = hand.translation();
  const Eigen::Vector3d grip = hand.linear().col(0), closing = hand.linear().col(1),
                        approach = hand.linear().col(2);
  if (-approach.z() < kPointingDownCos) return std::nullopt;
  const double yaw_cos = std::cos(options_.grasp_yaw_tolerance_rad);
  const Scene& scene = head_.scene();
  for (const auto& p : scene.primitives) {
    if (p.shape != Shape::kRevolution || p.owner < 0) continue;
    if (arms_[0].held == p.owner || arms_[1].held == p.owner) continue;
    const LitterKind& kind = litter_catalog()[static_cast<std::size_t>(p.kind)];
    const Eigen::Vector3d axis = p.world_from_local_rotation.col(2);
    const Eigen::Vector3d rel = g - p.world_from_local_translation;
    const double s = rel.dot(axis);
    if (s < 0.1 * kind.length || s > 0.9 * kind.length) continue;  // off the ends
    const double r = profile_radius(kind, s);
    if (r < 0.6 * kind.radius) continue;  // the neck: the claws slip off
    const Eigen::Vector3d d = rel - s * axis;
    const bool standing = std::abs(axis.dot(approach)) > yaw_cos;
    const bool along_grip = std::abs(axis.dot(grip)) > yaw_cos;
    if (standing) {
      if (d.norm() > options_.grasp_lateral_fraction * r) continue;
    } else if (along_grip) {
      if (std::abs(d.dot(closing)) > options_.grasp_lateral_fraction * r) continue;
      if (std::abs(d.dot(approach)) > options_.grasp_height_fraction * r) continue;
    } else {
      continue;  // the claws close across the wrong direction
    }
    *diameter = 2.0 * r;
    return p.owner;
  }
  return std::nullopt;
}

robot::Duration SimulatedRobot::set_hand_opening(Side side, double opening_m) {
  OSR_CHECK(std::isfinite(opening_m), "the opening must be finite");
  brake();
  const robot::ArmConfig& cfg = config_.arm(side);
  ArmState& a = arm(side);
  const double target = std::clamp(opening_m, cfg.hand_min_opening_m, cfg.hand_max_opening_m);
  double reached = target;
  if (target > a.opening && a.held) {
    // Opening drops the object where it is: it falls to the ground below the hand.
    Scene& scene = head_.scene();
    LitterObject& obj = scene.litter[static_cast<std::size_t>(*a.held)];
    const LitterKind& kind = litter_catalog()[static_cast<std::size_t>(obj.kind)];
    Eigen::Vector3d axis = obj.axis_world;
    axis.z() = 0.0;
    if (axis.norm() < 1e-6) axis = Eigen::Vector3d::UnitX();
    axis.normalize();
    const Eigen::Vector3d centre = obj.centre_world();
    obj.base_world = Eigen::Vector3d(centre.x(), centre.y(), kind.radius) - axis * kind.length / 2;
    obj.axis_world = axis;
    obj.standing = false;
    for (auto& p : scene.primitives)
      if (p.shape == Shape::kRevolution && p.owner == *a.held) {
        p.world_from_local_translation = obj.base_world;
        p.world_from_local_rotation =
            Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
        p.update_bound();
      }
    a.held.reset();
  } else if (target < a.opening && !a.held) {
    double diameter = 0.0;
    const std::optional<int> k = fitting_object(side, &diameter);
    // The open claws must clear the object to come down around it; then they stop on it.
    if (k && a.opening >= diameter + options_.opening_margin_m && target < diameter) {
      reached = diameter;
      a.held = k;
      const Primitive* p = litter_primitive(head_.scene(), *k);
      geometry::Transform world_from_object = geometry::Transform::Identity();
      world_from_object.linear() = p->world_from_local_rotation;
      world_from_object.translation() = p->world_from_local_translation;
      a.hand_from_object = world_from_hand(side).inverse() * world_from_object;
    }
  }
  const double t = std::abs(reached - a.opening) / cfg.hand_speed_m_s;
  a.opening = reached;
  advance(t, t > 0);
  return robot_duration(t);
}

cv::Mat SimulatedRobot::grab_hand_eye(Side side) {
  brake();
  Scene& scene = head_.scene();
  scene.set_time(head::to_seconds(head_.now()));
  const geometry::Transform world_from_camera =
      world_from_hand(side) * config_.arm(side).hand_eye.hand_from_camera;
  const std::size_t i = side == Side::kRight ? 0 : 1;
  last_hand_eye_[i] = hand_eye_[i].render(
      scene, world_from_camera, detail::mix64(options_.seed * 0x2545F491 + 31 * frames_++ + i));
  advance(head_.options().frame_period_s, false);
  return last_hand_eye_[i].bgr;
}

double SimulatedRobot::strain_gauge(Side side) const {
  std::normal_distribution<double> noise(0.0, options_.strain_noise_n);
  const ArmState& a = arm(side);
  if (!a.held) return std::abs(noise(rng_));
  const int kind = head_.scene().litter[static_cast<std::size_t>(*a.held)].kind;
  const double grip = kind == kSteelCanKind  ? options_.steel_can_grip_n
                      : kind >= kBottleKinds ? options_.aluminium_can_grip_n
                                             : options_.bottle_grip_n;
  return grip + noise(rng_);
}

bool SimulatedRobot::magnetic(Side side) const {
  const ArmState& a = arm(side);
  return a.held && head_.scene().litter[static_cast<std::size_t>(*a.held)].kind == kSteelCanKind;
}

void SimulatedRobot::remove_from_street(int object) {
  Scene& scene = head_.scene();
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    if (p.shape != Shape::kRevolution || p.owner != object) continue;
    scene.primitives.erase(scene.primitives.begin() + static_cast<std::ptrdiff_t>(i));
    if (i < scene.first_dynamic) --scene.first_dynamic;
    return;
  }
}

robot::Duration SimulatedRobot::release_into_bin(Side side, robot::Bin bin) {
  brake();
  const robot::ArmConfig& cfg = config_.arm(side);
  const robot::ArmJoints back = arm(side).q;
  const robot::ArmSolution over_bin = robot::inverse_kinematics(
      cfg, robot::HandTarget{config_.bin_position(bin), M_PI / 2, back[4]});
  OSR_CHECK(over_bin.ok(), "the validated config reaches its bins");
  robot::Duration took = *move_arm(side, over_bin.q);
  ArmState& a = arm(side);
  if (a.held) {
    collected_.push_back({*a.held, bin, head::to_seconds(head_.now())});
    remove_from_street(*a.held);
    a.held.reset();
  }
  took += set_hand_opening(side, cfg.hand_max_opening_m);
  took += *move_arm(side, back);
  return took;
}

robot::SafetyScan SimulatedRobot::safety_scan() {
  Scene& scene = head_.scene();
  scene.set_time(head::to_seconds(head_.now()));
  const robot::SafetyScannerConfig& s = config_.safety_scanner;
  int skip = kNoPrimitive;  // a held object hangs in front of the scanner: not a person
  for (const ArmState& a : arms_)
    if (a.held)
      for (std::size_t i = 0; i < scene.primitives.size(); ++i)
        if (scene.primitives[i].shape == Shape::kRevolution && scene.primitives[i].owner == *a.held)
          skip = static_cast<int>(i);
  robot::SafetyScan scan;
  // The front scanner's field is centred on +x, the rear one's (when fitted) on −x.
  auto sweep = [&](const Eigen::Vector2d& in_robot, double facing) {
    const Eigen::Vector2d at = robot::to_outer(world_pose_, in_robot);
    for (int k = 0; k < s.beams; ++k) {
      const double bearing =
          robot::wrap_angle(facing - 0.5 * s.fov_rad + s.fov_rad * k / (s.beams - 1));
      const double heading = world_pose_.theta + bearing;
      const Ray ray{{at.x(), at.y(), config_.safety_scanner_height_m},
                    {std::cos(heading), std::sin(heading), 0.0}};
      const Hit hit = cast_ray(scene, ray, s.max_range_m, {}, false, skip);
      scan.bearing_rad.push_back(bearing);
      scan.range_m.push_back(hit.hit() ? hit.t : std::numeric_limits<double>::quiet_NaN());
      scan.origin_in_robot.push_back(in_robot);
    }
  };
  sweep(s.position_in_robot, 0.0);
  if (s.rear_position_in_robot) sweep(*s.rear_position_in_robot, M_PI);
  return scan;
}

}  // namespace osr::sim
