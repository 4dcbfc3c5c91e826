#include "osr/sim/simulated_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "osr/core/units.hpp"
#include "osr/io/head_config.hpp"
#include "osr/robot/arm_kinematics.hpp"
#include "osr/robot/hand_eye_servo.hpp"
#include "osr/sim/pedestrian_avoidance.hpp"

namespace osr::sim {
namespace {

using robot::Side;

// A street with `bottles` + `cans` lying (or that share standing) litter and nothing else moving.
Scene litter_scene(std::uint64_t seed, int bottles, int cans, int pedestrians = 0,
                   double standing = 0.0) {
  SceneOptions o;
  o.bottles = bottles;
  o.cans = cans;
  o.pedestrians = pedestrians;
  o.clutter = 0;
  o.standing_fraction = standing;
  return make_street_scene(seed, o);
}

// The robot placed (heading 0) so that litter object 0's centre is at its grasp position.
geometry::Transform robot_at_object(const Scene& scene, const robot::RobotConfig& config) {
  const Eigen::Vector3d c = scene.litter[0].centre_world();
  geometry::Transform t = geometry::Transform::Identity();
  t.translation() =
      Eigen::Vector3d(c.x() - config.grasp_position.x(), c.y() - config.grasp_position.y(), 0.0);
  return t;
}

// The joints that put the right hand's grasp point on object 0's axis, pointing down, the
// grip axis along the object turned by `yaw_error`.
robot::ArmJoints grasp_joints(const Scene& scene, const geometry::Transform& world_from_robot,
                              const robot::RobotConfig& config, double yaw_error = 0.0) {
  const LitterObject& obj = scene.litter[0];
  const Eigen::Vector3d c = world_from_robot.inverse() * obj.centre_world();
  const Eigen::Vector3d axis = world_from_robot.linear().transpose() * obj.axis_world;
  robot::ArmSolution s = robot::inverse_kinematics(config.right_arm, {c});
  EXPECT_TRUE(s.ok());
  s.q[4] = *robot::roll_for_object_yaw(config.right_arm, s.q[0],
                                       std::atan2(axis.y(), axis.x()) + yaw_error, 0.0);
  return s.q;
}

// The mean image column of litter object 0 in the last hand-eye frame, relative to c_x
// (a truth-based stand-in for a detector in the hand-eye image); NaN when it is not seen.
double object_x_t(const SimulatedRobot& robot, const SimulatedHead& head) {
  const cv::Mat& prim = robot.last_hand_eye(Side::kRight).primitive;
  const int object =
      static_cast<int>(litter_primitive(head.scene(), 0) - head.scene().primitives.data());
  double sum = 0;
  int n = 0;
  for (int v = 0; v < prim.rows; ++v)
    for (int u = 0; u < prim.cols; ++u)
      if (prim.at<int>(v, u) == object) sum += u, ++n;
  return n > 100 ? sum / n - robot.config().right_arm.hand_eye.intrinsics.cx : NAN;
}

struct Fixture {
  explicit Fixture(Scene scene, const geometry::Transform& pose = geometry::Transform::Identity(),
                   std::uint64_t seed = 1)
      : head(std::move(scene), io::default_head_geometry(), {}, {}, pose),
        robot(head, {}, options(seed)) {}
  static SimulatedRobotOptions options(std::uint64_t seed) {
    SimulatedRobotOptions o;
    o.seed = seed;
    return o;
  }
  SimulatedHead head;
  SimulatedRobot robot;
};

// The robot placed so that a lying bottle (seed 11: a 0.035 m radius PET bottle) lies at its
// grasp position, with the arm joints that grasp it at its true pose.
struct BottleAhead {
  robot::RobotConfig config;
  Scene scene = litter_scene(11, 1, 0);
  geometry::Transform pose = robot_at_object(scene, config);
  Fixture f{scene, pose};
  robot::ArmJoints grasp = grasp_joints(scene, pose, config);
  robot::HandPose hand = robot::forward_kinematics(config.right_arm, grasp);
};

TEST(SimulatedRobotTest, DrivesStraightAndTurnsAsCommandedWithinSlip) {
  Fixture f(litter_scene(3, 0, 0));
  // 0.4 m/s for 3 s: 0.8 s ramps at 0.5 m/s² up and down: 0.16 + 0.88 + 0.16 = 1.2 m.
  EXPECT_EQ(f.robot.drive(0.4, 0.0, std::chrono::seconds(3)), std::chrono::seconds(3));
  f.robot.stop();
  EXPECT_NEAR(f.robot.odometry().x, 1.2, 0.01);
  EXPECT_NEAR(f.robot.odometry().y, 0.0, 1e-9);
  EXPECT_NEAR(head::to_seconds(f.head.now()), 3.8, 0.02);
  const robot::Pose2d truth = f.robot.true_pose();
  EXPECT_NEAR(truth.x, 1.2, 0.05);
  EXPECT_NEAR(truth.theta, 0.0, 3 * kDeg);
  EXPECT_NEAR(f.head.world_from_robot().translation().x(), truth.x, 1e-12);
  // Turn at 0.8 rad/s for 2 s: 0.4 s ramps at 2 rad/s²: 0.16 + 1.28 + 0.16 = 1.6 rad.
  const double theta0 = truth.theta, odo0 = f.robot.odometry().theta;
  f.robot.drive(0.0, 0.8, std::chrono::seconds(2));
  f.robot.stop();
  EXPECT_NEAR(f.robot.odometry().theta - odo0, 1.6, 0.01);
  EXPECT_NEAR(f.robot.true_pose().theta - theta0, 1.6, 0.08);
  // Commands beyond the limits are clamped to them.
  const robot::Pose2d before = f.robot.odometry();
  f.robot.drive(5.0, 0.0, std::chrono::seconds(4));
  f.robot.stop();
  const double moved = std::hypot(f.robot.odometry().x - before.x, f.robot.odometry().y - before.y);
  EXPECT_LT(moved, 0.8 * 4 + 0.8);
}

TEST(SimulatedRobotTest, OdometryDriftsButStaysBounded) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Fixture f(litter_scene(3, 0, 0), geometry::Transform::Identity(), seed);
    for (int k = 0; k < 10; ++k) f.robot.drive(0.5, 0.3, std::chrono::seconds(1));
    f.robot.stop();
    const robot::Pose2d o = f.robot.odometry(), t = f.robot.true_pose();
    const double error = std::hypot(o.x - t.x, o.y - t.y);
    EXPECT_GT(error, 1e-4) << "seed " << seed;  // it drifts
    EXPECT_LT(error, 0.25) << "seed " << seed;  // < 5 % of the ~5 m driven
  }
}

TEST(SimulatedRobotTest, ArmMovesAtItsJointSpeedsAndRefusesLimits) {
  Fixture f(litter_scene(3, 0, 0));
  const robot::ArmJoints from = f.robot.arm_joints(Side::kRight);
  robot::ArmJoints to = from;
  to[0] += 30 * kDeg;  // 0.5 s at 60°/s
  const auto took = f.robot.move_arm(Side::kRight, to);
  ASSERT_TRUE(took);
  EXPECT_NEAR(head::to_seconds(*took), 0.5, 1e-6);
  EXPECT_NEAR(head::to_seconds(f.head.now()), 0.5, 1e-6);
  to[4] = 4.0;
  EXPECT_FALSE(f.robot.move_arm(Side::kRight, to));
  EXPECT_EQ(f.robot.arm_joints(Side::kRight)[0], from[0] + 30 * kDeg);
}

// The default arms (config/osr02.yaml) rest folded, hands down before the shoulders — not at
// the zero joints IK used to fall back to (arms straight ahead, hands at shoulder height).
TEST(SimulatedRobotTest, RestPostureIsFoldedWithinTheJointLimits) {
  const robot::RobotConfig config;
  Fixture f(litter_scene(3, 0, 0));
  for (Side side : {Side::kRight, Side::kLeft}) {
    const robot::ArmConfig& arm = config.arm(side);
    const robot::ArmJoints q = SimulatedRobot::rest_posture(arm);
    EXPECT_TRUE(robot::within_limits(arm, q));
    EXPECT_GT(std::abs(q[2]), 90 * kDeg);  // the elbow folded
    const robot::HandPose hand = robot::forward_kinematics(arm, q);
    const Eigen::Vector3d d = hand.position - arm.shoulder_in_robot;
    EXPECT_NEAR(d.x(), 0.25, 1e-9);
    EXPECT_NEAR(d.y(), 0.0, 1e-9);
    EXPECT_NEAR(d.z(), -0.35, 1e-9);
    EXPECT_NEAR(hand.pitch_rad, M_PI / 2, 1e-9);  // pointing down
    EXPECT_EQ(f.robot.arm_joints(side), q);       // the robot starts in it
  }
}

TEST(SimulatedRobotTest, GraspAtTheTruePoseSucceedsAndTheBinTakesIt) {
  BottleAhead bottle;
  auto& [config, scene, pose, f, grasp, hand] = bottle;
  ASSERT_TRUE(f.robot.move_arm(Side::kRight, grasp_joints(scene, pose, config)));
  EXPECT_LT(f.robot.strain_gauge(Side::kRight), config.grip_force_threshold_n);
  f.robot.set_hand_opening(Side::kRight, 0.0);
  ASSERT_EQ(f.robot.held_object(Side::kRight), 0);
  const double diameter = f.robot.hand_opening(Side::kRight);
  EXPECT_GT(diameter, 0.04);  // stopped on the bottle, not closed
  EXPECT_TRUE(robot::grasp_confirmed(config, f.robot.strain_gauge(Side::kRight)));
  EXPECT_FALSE(f.robot.magnetic(Side::kRight));
  // The bottle travels with the hand.
  const Eigen::Vector3d before = f.head.scene().litter[0].centre_world();
  ASSERT_TRUE(f.robot.move_arm(Side::kRight, SimulatedRobot::rest_posture(config.right_arm)));
  EXPECT_GT(f.head.scene().litter[0].centre_world().z() - before.z(), 0.1);
  f.robot.release_into_bin(Side::kRight, robot::Bin::kOther);
  EXPECT_EQ(litter_primitive(f.head.scene(), 0), nullptr);  // gone from the street
  ASSERT_EQ(f.robot.collected().size(), 1u);
  EXPECT_EQ(f.robot.collected()[0].object, 0);
  EXPECT_EQ(f.robot.collected()[0].bin, robot::Bin::kOther);
  EXPECT_FALSE(f.robot.held_object(Side::kRight));
}

TEST(SimulatedRobotTest, GraspWithTheYawOffBy40DegreesFails) {
  BottleAhead bottle;
  auto& [config, scene, pose, f, grasp, hand] = bottle;
  ASSERT_TRUE(f.robot.move_arm(Side::kRight, grasp_joints(scene, pose, config, 40 * kDeg)));
  f.robot.set_hand_opening(Side::kRight, 0.0);
  EXPECT_FALSE(f.robot.held_object(Side::kRight));
  EXPECT_EQ(f.robot.hand_opening(Side::kRight), config.right_arm.hand_min_opening_m);
  EXPECT_FALSE(robot::grasp_confirmed(config, f.robot.strain_gauge(Side::kRight)));
  // Off by 3 cm across the claws: fails too.
  f.robot.set_hand_opening(Side::kRight, 0.12);
  const LitterObject& obj = scene.litter[0];
  robot::ArmJoints q = grasp_joints(scene, pose, config);
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(obj.axis_world).normalized();
  const robot::ArmSolution off = robot::inverse_kinematics(
      config.right_arm, {pose.inverse() * (obj.centre_world() + 0.03 * across), M_PI / 2, q[4]});
  ASSERT_TRUE(off.ok());
  ASSERT_TRUE(f.robot.move_arm(Side::kRight, off.q));
  f.robot.set_hand_opening(Side::kRight, 0.0);
  EXPECT_FALSE(f.robot.held_object(Side::kRight));
  // A hand not opened wide enough lands on the bottle.
  ASSERT_TRUE(f.robot.move_arm(Side::kRight, q));
  f.robot.set_hand_opening(Side::kRight, 0.03);
  f.robot.set_hand_opening(Side::kRight, 0.0);
  EXPECT_FALSE(f.robot.held_object(Side::kRight));
  // Opened wide and at the true pose: it holds.
  f.robot.set_hand_opening(Side::kRight, 0.12);
  f.robot.set_hand_opening(Side::kRight, 0.0);
  EXPECT_EQ(f.robot.held_object(Side::kRight), 0);
}

TEST(SimulatedRobotTest, OnlyTheSteelCanIsMagnetic) {
  const robot::RobotConfig config;
  bool saw_steel = false, saw_aluminium = false;
  for (std::uint64_t seed = 1; seed < 40 && !(saw_steel && saw_aluminium); ++seed) {
    Scene scene = litter_scene(seed, 0, 1);
    const int kind = scene.litter[0].kind;
    if ((kind == 13 && saw_steel) || (kind == 12 && saw_aluminium)) continue;
    const geometry::Transform pose = robot_at_object(scene, config);
    Fixture f(scene, pose);
    ASSERT_TRUE(f.robot.move_arm(Side::kRight, grasp_joints(scene, pose, config)));
    f.robot.set_hand_opening(Side::kRight, 0.0);
    ASSERT_EQ(f.robot.held_object(Side::kRight), 0) << "seed " << seed;
    EXPECT_EQ(f.robot.magnetic(Side::kRight), kind == 13);
    EXPECT_EQ(robot::sort_bin(f.robot.magnetic(Side::kRight)),
              kind == 13 ? robot::Bin::kSteelCans : robot::Bin::kOther);
    (kind == 13 ? saw_steel : saw_aluminium) = true;
  }
  EXPECT_TRUE(saw_steel && saw_aluminium);
}

TEST(SimulatedRobotTest, PedestrianInFrontShowsInTheSafetyScan) {
  Scene scene = litter_scene(5, 0, 0, 1);
  scene.pedestrians[0].speed = 0.0;
  scene.pedestrians[0].x = 1.5;  // 1.2 m ahead of the scanner at x = 0.3
  scene.pedestrians[0].y0 = 0.0;
  scene.set_time(0.0);
  Fixture f(scene);
  const robot::SafetyScan scan = f.robot.safety_scan();
  ASSERT_EQ(scan.range_m.size(), 2u * 541u);  // front and rear scanner
  ASSERT_EQ(scan.origin_in_robot.size(), scan.range_m.size());
  const auto nearest = robot::nearest_return(scan);
  ASSERT_TRUE(nearest);
  // The nearer leg: 0.10 m before the pedestrian's centre, 6.5 cm radius.
  EXPECT_NEAR(*nearest, 1.2 - 0.10 - 0.065, 0.02);
  EXPECT_TRUE(robot::people_within(scan, 1.2));
  EXPECT_FALSE(robot::safety_stop(f.robot.config(), scan));  // 0.8 m: not yet
  EXPECT_TRUE(f.robot.pedestrian_contacts().empty());
  // Told to drive on, the safety controller halts the base before it reaches the person.
  f.robot.drive(0.5, 0.0, std::chrono::seconds(3));
  f.robot.stop();
  EXPECT_TRUE(f.robot.pedestrian_contacts().empty());
  EXPECT_GE(f.robot.protective_stops(), 1);
  EXPECT_GT(f.robot.true_pose().x, 0.05);  // it did drive some way first
}

// The tallest litter standing up (a 2 L bottle, 0.31 m) 0.4 m ahead of the front scanner: the
// scan plane passes over it, so the robot may drive up to the litter it has come for; a plane
// at the old 0.30 m saw it and stopped the robot for good.
TEST(SimulatedRobotTest, SafetyScanPassesOverStandingLitter) {
  const int tallest = 3;  // pet2000_cola
  for (std::uint64_t seed = 1;; ++seed) {
    ASSERT_LT(seed, 400u) << "no standing 2 L bottle in the scenes tried";
    const Scene scene = litter_scene(seed, 1, 0, 0, 1.0);
    if (scene.litter[0].kind != tallest || !scene.litter[0].standing) continue;
    const Eigen::Vector3d c = scene.litter[0].centre_world();
    geometry::Transform pose = geometry::Transform::Identity();
    pose.translation() = Eigen::Vector3d(c.x() - 0.70, c.y(), 0.0);
    auto hits_bottle = [&](double height) {
      robot::RobotConfig config;
      config.safety_scanner_height_m = height;
      SimulatedHead head(scene, io::default_head_geometry(), {}, {}, pose);
      SimulatedRobot body(head, config);
      const robot::SafetyScan scan = body.safety_scan();
      for (std::size_t i = 0; i < scan.range_m.size(); ++i)
        if (scan.range_m[i] < 0.6 && scan.origin_in_robot[i].x() > 0) return true;
      return false;
    };
    EXPECT_FALSE(hits_bottle(robot::RobotConfig{}.safety_scanner_height_m));
    EXPECT_TRUE(hits_bottle(0.30));
    return;
  }
}

TEST(SimulatedRobotTest, WithoutTheSafetyControllerDrivingIntoAPersonIsAContact) {
  Scene scene = litter_scene(5, 0, 0, 1);
  scene.pedestrians[0].speed = 0.0;  // standing still: nothing to avoid along a path
  scene.pedestrians[0].x = 1.5;
  scene.pedestrians[0].y0 = 0.0;
  scene.set_time(0.0);
  robot::RobotConfig config;
  config.safety_stop_response_s = 0.0;
  SimulatedHead head(scene, io::default_head_geometry());
  SimulatedRobot body(head, config);
  body.drive(0.5, 0.0, std::chrono::seconds(3));
  body.stop();
  ASSERT_EQ(body.pedestrian_contacts().size(), 1u);
  EXPECT_TRUE(body.pedestrian_contacts()[0].robot_moving);
}

// A pedestrian walking up behind the robot (heading +y, the walker along +y from 3 m behind,
// faster than the robot) who does not avoid it: the rear scanner halts the base before they
// meet; with the front scanner only, the robot drives on and is run into while moving.
struct FromBehind {
  explicit FromBehind(bool rear_scanner) {
    Scene scene = litter_scene(5, 0, 0, 1);
    Pedestrian& p = scene.pedestrians[0];
    p.x = 0.0;
    p.y_min = -100;
    p.y_max = 100;
    p.y0 = -3.0;
    p.speed = 1.0;
    scene.set_time(0.0);
    geometry::Transform pose = geometry::Transform::Identity();
    pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    robot::RobotConfig config;
    if (!rear_scanner) config.safety_scanner.rear_position_in_robot.reset();
    SimulatedRobotOptions o;
    o.pedestrians_avoid = false;
    head = std::make_unique<SimulatedHead>(scene, io::default_head_geometry(), UrgParameters{},
                                           SimulatedHeadOptions{}, pose);
    body = std::make_unique<SimulatedRobot>(*head, config, o);
    for (int k = 0; k < 16; ++k) body->drive(0.2, 0.0, std::chrono::milliseconds(250));
    body->stop();
  }
  int contacts_while_moving() const {
    int n = 0;
    for (const PedestrianContact& c : body->pedestrian_contacts()) n += c.robot_moving;
    return n;
  }
  std::unique_ptr<SimulatedHead> head;
  std::unique_ptr<SimulatedRobot> body;
};

TEST(SimulatedRobotTest, PedestrianWalkingAtTheRobotFromBehindStopsIt) {
  const FromBehind with_rear(true);
  EXPECT_GE(with_rear.body->protective_stops(), 1);
  EXPECT_EQ(with_rear.contacts_while_moving(), 0);
  // It walked on into the halted robot: a contact, counted, with the robot standing.
  ASSERT_FALSE(with_rear.body->pedestrian_contacts().empty());
  const FromBehind front_only(false);
  EXPECT_GE(front_only.contacts_while_moving(), 1);
}

TEST(SimulatedRobotTest, PedestriansWalkAroundTheRobot) {
  Scene scene = litter_scene(5, 0, 0, 1);
  Pedestrian& p = scene.pedestrians[0];
  p.x = 0.1;  // the path crosses the robot's footprint
  p.y_min = -100;
  p.y_max = 100;
  p.y0 = -4.0;
  p.speed = 1.2;
  scene.set_time(0.0);
  SimulatedHead head(scene, io::default_head_geometry());
  SimulatedRobotOptions o;
  robot::RobotConfig config;
  config.safety_stop_response_s = 0.0;
  SimulatedRobot body(head, config, o);
  double nearest = 1e9;
  for (int k = 0; k < 200; ++k) {  // 10 s, standing
    head.wait(std::chrono::milliseconds(50));
    head.scene().set_time(head::to_seconds(head.now()));
    nearest = std::min(nearest, head.scene().pedestrians[0].position(head.scene().time_s).norm());
  }
  EXPECT_TRUE(body.pedestrian_contacts().empty());
  EXPECT_GT(nearest, config.base.footprint_radius_m + kPedestrianBodyRadiusM);
  const Eigen::Vector2d end = head.scene().pedestrians[0].position(head.scene().time_s);
  EXPECT_GT(end.y(), 2.0);                  // past the robot
  EXPECT_LT(std::abs(end.x() - 0.1), 0.2);  // and back on the path
}

// The hand 0.25 m above a lying bottle, grip axis along it: the bottle is centred in x in the
// hand-eye image (x_t = 0 means between the claws); moved across the claws, it shows on the
// side the servo's law expects (object at +x: move the hand along the camera's +x).
TEST(SimulatedRobotTest, HandEyeImageCentresTheObjectBetweenTheClaws) {
  BottleAhead bottle;
  auto& [config, scene, pose, f, grasp, hand] = bottle;
  auto centroid_x = [&](const Eigen::Vector3d& offset) {
    const robot::ArmSolution s = robot::inverse_kinematics(
        config.right_arm,
        {hand.position + Eigen::Vector3d(0, 0, 0.25) + offset, M_PI / 2, grasp[4]});
    EXPECT_TRUE(s.ok());
    EXPECT_TRUE(f.robot.move_arm(Side::kRight, s.q));
    f.robot.grab_hand_eye(Side::kRight);
    return object_x_t(f.robot, f.head);
  };
  EXPECT_NEAR(centroid_x(Eigen::Vector3d::Zero()), 0.0, 4.0);
  const Eigen::Vector3d closing = hand.rotation.col(1);  // the camera's x axis
  EXPECT_LT(centroid_x(0.04 * closing), -15.0);          // hand moved +x: the object shows at −x
}

// §10.3 on the simulated body: pre-positioned 2.5 cm off across the bottle (a grasp there
// fails), the hand-eye servo on the rendered image centres it; descending and closing holds it.
TEST(SimulatedRobotTest, HandEyeServoOnTheRenderedImageFixesALateralError) {
  BottleAhead bottle;
  auto& [config, scene, pose, f, grasp, hand] = bottle;
  const double centre_z = hand.position.z();
  robot::ArmSolution s = robot::inverse_kinematics(
      config.right_arm, {hand.position + 0.025 * hand.rotation.col(1) + Eigen::Vector3d(0, 0, 0.25),
                         M_PI / 2, grasp[4] + 0.15});
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(f.robot.move_arm(Side::kRight, s.q));
  robot::HandEyeServoOptions servo;
  servo.gain_per_s = servo.roll_gain_per_s = 10.0;  // fewer frames for the test
  bool centred = false;
  for (int step = 0; step < 12 && !centred; ++step) {
    f.robot.grab_hand_eye(Side::kRight);
    const double x_t = object_x_t(f.robot, f.head);
    ASSERT_TRUE(std::isfinite(x_t));
    const robot::ArmJoints q = f.robot.arm_joints(Side::kRight);
    const double depth =
        robot::forward_kinematics(config.right_arm, q).position.z() + 0.10 - centre_z;
    const robot::ServoStep next =
        robot::hand_eye_servo_step(config.right_arm, q, {x_t, depth, grasp[4]}, servo);
    centred = next.centred;
    if (centred) break;
    s = robot::inverse_kinematics(config.right_arm, next.target);
    ASSERT_TRUE(s.ok());
    ASSERT_TRUE(f.robot.move_arm(Side::kRight, s.q));
  }
  ASSERT_TRUE(centred);
  robot::HandPose now =
      robot::forward_kinematics(config.right_arm, f.robot.arm_joints(Side::kRight));
  now.position.z() = centre_z;
  s = robot::inverse_kinematics(config.right_arm,
                                {now.position, M_PI / 2, f.robot.arm_joints(Side::kRight)[4]});
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(f.robot.move_arm(Side::kRight, s.q));
  f.robot.set_hand_opening(Side::kRight, 0.0);
  EXPECT_EQ(f.robot.held_object(Side::kRight), 0);
}

TEST(SimulatedRobotTest, HandEyeImageIsRenderedAndTakesAFrame) {
  Fixture f(litter_scene(3, 1, 0));
  const cv::Mat image = f.robot.grab_hand_eye(Side::kRight);
  EXPECT_EQ(image.cols, 320);
  EXPECT_EQ(image.rows, 240);
  EXPECT_EQ(image.type(), CV_8UC3);
  EXPECT_GT(f.head.now(), head::Duration(0));
}

}  // namespace
}  // namespace osr::sim
