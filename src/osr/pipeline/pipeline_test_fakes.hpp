#pragma once
// Fakes of the pipeline tests: a simulated head at low resolution over a street with one item,
// an oracle detector that boxes the item where it projects, and a robot body that drives as a
// unicycle (moving the simulated head with it), grips when told the item's true place and yaw,
// and returns scripted safety scans.

#include <cmath>
#include <functional>
#include <limits>

#include "osr/cloud/bottle_posture.hpp"
#include "osr/geometry/pinhole_camera.hpp"
#include "osr/geometry/transform.hpp"
#include "osr/pipeline/pipeline.hpp"
#include "osr/sim/litter_catalog.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/simulated_head.hpp"

namespace osr::pipeline::testing {

// The default head with images half the size (fast to render).
inline geometry::HeadGeometry small_head() {
  geometry::HeadGeometry g;
  g.left_intrinsics = geometry::scaled_to_width(g.left_intrinsics, 320);
  g.right_intrinsics = geometry::scaled_to_width(g.right_intrinsics, 320);
  g.kinematics.tilt.min_angle = -30.0 * M_PI / 180.0;
  g.kinematics.tilt.max_angle = 75.0 * M_PI / 180.0;
  g.kinematics.pan.min_angle = -120.0 * M_PI / 180.0;
  g.kinematics.pan.max_angle = 120.0 * M_PI / 180.0;
  return g;
}

// A street with one item `kind` lying at (x, y) with axis yaw `yaw`, nobody walking (or one
// pedestrian far away, for a test to move).
// yaw NaN: the item stands upright on its base at (x, y).
inline sim::Scene one_item_scene(int kind, double x, double y, double yaw, int pedestrians = 0) {
  sim::SceneOptions o;
  o.bottles = 1;
  o.cans = 0;
  o.pedestrians = pedestrians;
  o.clutter = 0;
  o.light = sim::Light::kOvercast;
  sim::Scene s = sim::make_street_scene(7, o);
  sim::LitterObject& ob = s.litter.at(0);
  const double r = sim::litter_catalog().at(kind).radius;
  const double len = sim::litter_catalog().at(kind).length;
  ob.kind = kind;
  ob.standing = std::isnan(yaw);
  ob.axis_world =
      ob.standing ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  ob.base_world = ob.standing ? Eigen::Vector3d(x, y, 0.0)
                              : Eigen::Vector3d(x, y, r) - 0.5 * len * ob.axis_world;
  // Re-pose its primitive.
  for (sim::Primitive& p : s.primitives)
    if (p.owner == 0 && p.shape == sim::Shape::kRevolution) {
      p.kind = kind;
      const Eigen::Vector3d z = ob.axis_world;
      const Eigen::Vector3d xa =
          ob.standing ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ().cross(z).normalized();
      p.world_from_local_rotation.col(0) = xa;
      p.world_from_local_rotation.col(1) = z.cross(xa);
      p.world_from_local_rotation.col(2) = z;
      p.world_from_local_translation = ob.base_world;
      p.update_bound();
    }
  for (sim::Pedestrian& p : s.pedestrians) {  // parked far down the street
    p.x = 11.0;
    p.speed = 0.0;
  }
  s.set_time(0.0);
  return s;
}

inline double yaw_difference(double a, double b) {  // mod π
  return std::abs(std::remainder(a - b, M_PI));
}

class FakeBody : public robot::RobotBody {
 public:
  explicit FakeBody(sim::SimulatedHead& head) : head_(head) {}

  const robot::RobotConfig& config() const override { return config_; }
  robot::Pose2d odometry() const override { return pose_; }
  robot::Duration drive(double v, double omega, robot::Duration d) override {
    v = std::clamp(v, -config_.base.max_speed_m_s, config_.base.max_speed_m_s);
    omega = std::clamp(omega, -config_.base.max_turn_rad_s, config_.base.max_turn_rad_s);
    const double dt = std::chrono::duration<double>(d).count();
    for (int i = 0; i < 10; ++i) {
      pose_.theta += omega * dt / 10;
      pose_.x += v * std::cos(pose_.theta) * dt / 10;
      pose_.y += v * std::sin(pose_.theta) * dt / 10;
    }
    geometry::Transform t = geometry::Transform::Identity();
    t.linear() = Eigen::AngleAxisd(pose_.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.translation() = Eigen::Vector3d(pose_.x, pose_.y, 0.0);
    head_.set_world_from_robot(t);
    head_.wait(d);
    return d;
  }
  void stop() override { ++stops; }
  robot::ArmJoints arm_joints(robot::Side) const override { return q_; }
  std::optional<robot::Duration> move_arm(robot::Side, const robot::ArmJoints& q) override {
    arm_moves_while_person_near += person_near_now ? 1 : 0;
    ++arm_moves;
    q_ = q;
    head_.wait(std::chrono::milliseconds(500));
    return std::chrono::milliseconds(500);
  }
  robot::Duration set_hand_opening(robot::Side, double m) override {
    opening_ = m;
    if (m > 0.05) held_ = false;
    return std::chrono::milliseconds(200);
  }
  double hand_opening(robot::Side) const override { return opening_; }
  cv::Mat grab_hand_eye(robot::Side) override {
    return cv::Mat(60, 80, CV_8UC3, cv::Scalar(90, 90, 90));
  }
  double strain_gauge(robot::Side) const override { return held_ ? 5.0 : 0.1; }
  bool magnetic(robot::Side) const override { return held_ && magnetic_item; }
  robot::Duration release_into_bin(robot::Side, robot::Bin bin) override {
    if (held_) binned.push_back(bin);
    held_ = false;
    head_.wait(std::chrono::seconds(2));
    return std::chrono::seconds(2);
  }
  robot::SafetyScan safety_scan() override {
    ++safety_scans;
    robot::SafetyScan s;
    s.bearing_rad = {0.0};
    person_near_now = person_script && person_script(head::to_seconds(head_.now()));
    s.range_m = {person_near_now ? 0.5 : std::numeric_limits<double>::quiet_NaN()};
    return s;
  }

  // The grasp closes on the item when told its true place (within 4 cm) and yaw (within 15°).
  void close_on(const cloud::BottlePosture& p, const Eigen::Vector3d& truth_robot,
                double truth_yaw) {
    const bool place = (p.center.head<2>() - truth_robot.head<2>()).norm() < 0.04;
    const bool yaw = p.standing || yaw_difference(p.yaw, truth_yaw) < 15.0 * M_PI / 180.0;
    held_ = place && yaw;
    opening_ = held_ ? 0.06 : 0.0;
  }

  std::function<bool(double t_s)> person_script;  // a person within 0.5 m at time t
  bool magnetic_item = false;
  bool person_near_now = false;
  int arm_moves = 0, arm_moves_while_person_near = 0, stops = 0, safety_scans = 0;
  std::vector<robot::Bin> binned;

 private:
  sim::SimulatedHead& head_;
  robot::RobotConfig config_;
  robot::Pose2d pose_;
  robot::ArmJoints q_{};
  double opening_ = 0.1;
  bool held_ = false;
};

}  // namespace osr::pipeline::testing
