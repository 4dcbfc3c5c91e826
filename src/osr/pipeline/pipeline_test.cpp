// The pipeline stepping on a simulated head (low resolution, one item) and a fake body: a full
// pick cycle, the retry after a wrong yaw, the can bin, a person stopping the arm.

#include "osr/pipeline/pipeline.hpp"

#include <gtest/gtest.h>

#include "osr/geometry/head_geometry.hpp"
#include "osr/pipeline/pipeline_test_fakes.hpp"
#include "osr/pipeline/stereo_check.hpp"

namespace osr::pipeline {
namespace {

using testing::FakeBody;

struct Rig {
  sim::SimulatedHead head;
  FakeBody body;
  bool picked = false;
  std::optional<cv::Rect2d> phantom;  // the detector reports this box instead
  int grasp_calls = 0;
  double yaw_error_first_attempt = 0.0;  // added to the measured yaw on the first grasp
  bool yaw_error_always = false;         // … and on every later one
  bool camera_blind = false;             // the camera's detector finds nothing
  std::optional<Eigen::Vector3d> decoy;  // Σw: the detector reports this point instead
  bool stereo = false;                   // Methods::stereo on the head's pair
  int sweeps = 0;                        // scans given to detect_with_scan

  explicit Rig(sim::Scene scene) : head(std::move(scene), testing::small_head()), body(head) {}

  Eigen::Vector3d truth_robot() const {
    return geometry::inverse(head.world_from_robot()) * head.scene().litter[0].centre_world();
  }
  double truth_yaw_robot() const {
    const Eigen::Vector3d a =
        head.world_from_robot().linear().transpose() * head.scene().litter[0].axis_world;
    return std::atan2(a.y(), a.x());
  }

  Methods methods() {
    Methods m;
    m.detect = [this](const cv::Mat& bgr) {
      std::vector<cv::Rect2d> boxes;
      if (picked || !body.binned.empty() || camera_blind) return boxes;
      if (phantom) return std::vector<cv::Rect2d>{*phantom};
      const Eigen::Vector3d at =
          decoy ? geometry::inverse(head.world_from_robot()) * *decoy : truth_robot();
      const geometry::HeadPoint p =
          geometry::locate_robot_point(head.geometry(), head.angles(), at);
      if (p.left.ok() && bgr.cols == head.geometry().left_intrinsics.width)
        boxes.emplace_back(p.left.pixel.x() - 14, p.left.pixel.y() - 6, 28, 12);
      return boxes;
    };
    // The fusion's part, faked: the scan's points above the floor near the item, as its body.
    m.detect_with_scan = [this](const cv::Mat&, const PointGrid& scan,
                                const geometry::MotorAngles&) {
      ++sweeps;
      std::vector<ScanDetection> found;
      if (!body.binned.empty()) return found;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int n = 0;
      for (const Eigen::Vector3f& p : scan.points)
        if (p.allFinite() && p.z() > 0.01 &&
            (p.cast<double>().head<2>() - truth_robot().head<2>()).norm() < 0.15)
          sum += p.cast<double>(), ++n;
      if (n >= 5) found.push_back({cv::Rect2d(0, 0, 10, 10), Eigen::Vector3d(sum / n)});
      return found;
    };
    m.approach = [](const Eigen::Vector2d& t, const Eigen::Vector2d& goal) {
      const Eigen::Vector2d e = t - goal;
      DriveCommand c;
      c.omega = 1.5 * std::atan2(e.y(), t.x());
      c.v = std::clamp(1.0 * e.x(), -0.5, 0.5) * std::max(0.0, std::cos(std::atan2(e.y(), t.x())));
      c.arrived = e.norm() < 0.02;
      return c;
    };
    m.grasp = [this](robot::RobotBody& b, const cloud::BottlePosture& measured,
                     const SafetyGate& gate) {
      cloud::BottlePosture p = measured;
      if (grasp_calls++ == 0 || yaw_error_always) p.yaw += yaw_error_first_attempt;
      for (int i = 0; i < 3; ++i) {
        if (!gate()) return GraspResult{};
        b.move_arm(robot::Side::kRight, {0.1 * i, 0, 0, 0, 0});
      }
      body.close_on(p, truth_robot(), truth_yaw_robot());
      return GraspResult{true, {}};
    };
    m.person_near = [](const robot::SafetyScan& s, const robot::RobotConfig& c) {
      for (double r : s.range_m)
        if (r < c.safety_distance_m) return true;
      return false;
    };
    if (stereo) m.stereo = stereo_check(head.geometry());
    return m;
  }

  PipelineRun run(PipelineOptions o = {}) {
    o.search_pans = {0.0, 0.5, -0.5};
    o.search_tilts = {0.436332};
    o.search_drives = 0;
    o.max_seconds = 300;
    o.scan_lines = 24;
    Pipeline p(head, body, methods(), o);
    const PipelineRun r = p.run();
    return r;
  }
};

std::vector<State> visited(const PipelineRun& r) {
  std::vector<State> s;
  for (const Event& e : r.events)
    if (e.kind == EventKind::kTransition) s.push_back(e.to);
  return s;
}

bool visits(const PipelineRun& r, State s) {
  const auto v = visited(r);
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(Pipeline, FullPickCyclePicksUpTheBottle) {
  Rig rig(testing::one_item_scene(0, 1.6, 0.3, 0.6));
  const PipelineRun r = rig.run();
  ASSERT_EQ(r.targets.size(), 1u);
  const TargetRecord& t = r.targets[0];
  EXPECT_TRUE(t.collected);
  EXPECT_EQ(t.grasp_attempts, 1);
  ASSERT_TRUE(t.posture);
  EXPECT_LT(testing::yaw_difference(t.posture->yaw, rig.truth_yaw_robot()), 10 * M_PI / 180);
  ASSERT_EQ(rig.body.binned.size(), 1u);
  EXPECT_EQ(rig.body.binned[0], robot::Bin::kOther);
  for (State s : {State::kConfirm, State::kTrack, State::kScan, State::kMeasure, State::kApproach,
                  State::kGrasp, State::kCheck, State::kSort, State::kDone})
    EXPECT_TRUE(visits(r, s)) << to_string(s);
  EXPECT_EQ(r.events.back().to, State::kDone);
  EXPECT_EQ(r.safety_stops, 0);
  EXPECT_GT(r.path.size(), 2u);  // it drove
}

TEST(Pipeline, TargetOnlyTheLrfFindsIsFoundAndCollected) {
  for (LrfSearch mode : {LrfSearch::kEmptyRound, LrfSearch::kEveryView}) {
    SCOPED_TRACE(to_string(mode));
    Rig rig(testing::one_item_scene(0, 1.6, 0.3, 0.6));
    rig.camera_blind = true;
    PipelineOptions o;
    o.lrf_search = mode;
    const PipelineRun r = rig.run(o);
    ASSERT_EQ(r.targets.size(), 1u);
    EXPECT_TRUE(r.targets[0].collected);
    ASSERT_EQ(rig.body.binned.size(), 1u);
    EXPECT_FALSE(visits(r, State::kConfirm));  // the scan's body confirmed it
    const auto found = std::find_if(r.events.begin(), r.events.end(), [](const Event& e) {
      return e.from == State::kSearch && e.outcome == Outcome::kFoundByScan && e.to == State::kScan;
    });
    ASSERT_NE(found, r.events.end());
    // kEmptyRound: the three views went by empty to the camera before the first sweep.
    const auto empty = std::count_if(r.events.begin(), found, [](const Event& e) {
      return e.outcome == Outcome::kNothingFound;
    });
    EXPECT_GE(empty, mode == LrfSearch::kEmptyRound ? 3 : 0);
    EXPECT_GT(rig.sweeps, 0);
    EXPECT_EQ(r.events.back().to, State::kDone);
  }
}

TEST(Pipeline, LrfSearchModesRoundTripTheirNames) {
  for (LrfSearch m : {LrfSearch::kOff, LrfSearch::kEmptyRound, LrfSearch::kEveryView})
    EXPECT_EQ(lrf_search_from_string(to_string(m)), m);
  EXPECT_FALSE(lrf_search_from_string("sometimes"));
}

TEST(Pipeline, WithoutTheLrfSearchABlindCameraFindsNothing) {
  Rig rig(testing::one_item_scene(0, 1.6, 0.3, 0.6));
  rig.camera_blind = true;
  const PipelineRun r = rig.run();  // lrf_search off by default
  EXPECT_TRUE(r.targets.empty());
  EXPECT_EQ(rig.sweeps, 0);
  EXPECT_EQ(r.events.back().outcome, Outcome::kStreetClear);
}

TEST(Pipeline, SensingOnlyMeasuresTheTargetAndNeverDrivesOrGrasps) {
  Rig rig(testing::one_item_scene(0, 1.6, 0.3, 0.6));
  PipelineOptions o;
  o.sensing_only = true;
  const PipelineRun r = rig.run(o);
  ASSERT_EQ(r.targets.size(), 1u);
  const TargetRecord& t = r.targets[0];
  EXPECT_TRUE(t.not_executed);
  EXPECT_FALSE(t.collected);
  EXPECT_EQ(t.cause, FailureCause::kNone);
  ASSERT_TRUE(t.posture);
  EXPECT_LT((t.posture->center.head<2>() - rig.truth_robot().head<2>()).norm(), 0.05);
  for (State s : {State::kApproach, State::kGrasp, State::kCheck, State::kSort})
    EXPECT_FALSE(visits(r, s)) << to_string(s);
  EXPECT_EQ(rig.grasp_calls, 0);
  EXPECT_EQ(r.path.size(), 1u);  // it never drove
  const auto measured = std::find_if(r.events.begin(), r.events.end(), [](const Event& e) {
    return e.from == State::kMeasure && e.to == State::kSearch;
  });
  ASSERT_NE(measured, r.events.end());
  EXPECT_NE(measured->reason.find("not executed"), std::string::npos) << measured->reason;
  // The measured target is not pursued again: the search ends with the street clear.
  EXPECT_EQ(r.events.back().to, State::kDone);
}

TEST(Pipeline, WrongYawFailsTheGraspAndTheRetrySucceeds) {
  Rig rig(testing::one_item_scene(0, 1.4, -0.2, -0.4));
  rig.yaw_error_first_attempt = 70.0 * M_PI / 180.0;
  const PipelineRun r = rig.run();
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_TRUE(r.targets[0].collected);
  EXPECT_EQ(r.targets[0].grasp_attempts, 2);
  // The failed check re-measured before the second grasp.
  bool retried = false;
  for (std::size_t i = 0; i + 1 < r.events.size(); ++i)
    if (r.events[i].from == State::kCheck && r.events[i].outcome == Outcome::kNotHeld)
      retried = r.events[i].to == State::kScan;
  EXPECT_TRUE(retried);
}

TEST(Pipeline, GraspThatNeverHoldsGivesUpAfterTheBound) {
  Rig rig(testing::one_item_scene(0, 1.4, -0.2, -0.4));
  rig.yaw_error_first_attempt = 70.0 * M_PI / 180.0;
  PipelineOptions o;
  o.retries.max_grasp_attempts = 1;
  const PipelineRun r = rig.run(o);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_FALSE(r.targets[0].collected);
  EXPECT_EQ(r.targets[0].cause, FailureCause::kGraspMissed);
}

TEST(Pipeline, GivenUpTargetIsLookedAtAgainLater) {
  Rig rig(testing::one_item_scene(0, 1.4, -0.2, -0.4));
  rig.yaw_error_first_attempt = 70.0 * M_PI / 180.0;
  PipelineOptions o;
  o.retries.max_grasp_attempts = 1;
  o.revisit_after_s = 0.0;
  const PipelineRun r = rig.run(o);
  ASSERT_EQ(r.targets.size(), 2u);
  EXPECT_EQ(r.targets[0].cause, FailureCause::kGraspMissed);
  EXPECT_TRUE(r.targets[1].collected);  // the second look, with the right yaw
  ASSERT_EQ(rig.body.binned.size(), 1u);
}

// A target whose every grasp fails: pursued once and then max_revisits times more.
PipelineRun run_never_held(int revisits) {
  Rig rig(testing::one_item_scene(0, 1.4, -0.2, -0.4));
  rig.yaw_error_first_attempt = 70.0 * M_PI / 180.0;
  rig.yaw_error_always = true;
  PipelineOptions o;
  o.retries.max_grasp_attempts = 1;
  o.revisit_after_s = 0.0;
  o.max_revisits = revisits;
  return rig.run(o);
}

TEST(Pipeline, RevisitsOfAGivenUpTargetAreBounded) {
  const PipelineRun r = run_never_held(2);
  EXPECT_EQ(r.targets.size(), 3u);
  for (const TargetRecord& t : r.targets) EXPECT_FALSE(t.collected);
  EXPECT_EQ(r.events.back().to, State::kDone);
}

TEST(Pipeline, WithoutRevisitsAGivenUpTargetIsNotLookedAtAgain) {
  const PipelineRun r = run_never_held(0);
  EXPECT_EQ(r.targets.size(), 1u);
  EXPECT_EQ(r.events.back().to, State::kDone);
}

TEST(Pipeline, SteelCanGoesToTheCanBin) {
  Rig rig(testing::one_item_scene(sim::kBottleKinds + 1, 1.3, 0.1, 0.3));
  rig.body.magnetic_item = true;
  const PipelineRun r = rig.run();
  ASSERT_EQ(rig.body.binned.size(), 1u);
  EXPECT_EQ(rig.body.binned[0], robot::Bin::kSteelCans);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_EQ(r.targets[0].bin, robot::Bin::kSteelCans);
}

TEST(Pipeline, PersonSteppingInStopsTheArmUntilClear) {
  Rig rig(testing::one_item_scene(0, 1.4, 0.2, 0.2));
  // The person steps in once the robot is at the item (the grasp starts after ~30 s).
  double in_at = -1;
  rig.body.person_script = [&](double t) {
    if (in_at < 0 && rig.body.arm_moves > 0) in_at = t;
    return in_at >= 0 && t < in_at + 3.0;
  };
  const PipelineRun r = rig.run();
  EXPECT_EQ(r.safety_stops, 1);
  EXPECT_EQ(rig.body.arm_moves_while_person_near, 0);
  EXPECT_GE(rig.body.stops, 1);
  bool stopped = false, cleared = false;
  for (const Event& e : r.events) {
    stopped |= e.kind == EventKind::kSafetyStop && e.from == State::kGrasp;
    cleared |= e.kind == EventKind::kSafetyClear && stopped;
  }
  EXPECT_TRUE(stopped);
  EXPECT_TRUE(cleared);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_TRUE(r.targets[0].collected);  // it resumed
}

TEST(Pipeline, DetectionThatTheTrackerCannotHoldIsNotPursued) {
  Rig rig(testing::one_item_scene(0, 3.0, 1.5, 0.2));
  rig.phantom = cv::Rect2d(150, 150, 28, 12);  // plain grey ground in front: no hue to follow
  const PipelineRun r = rig.run();
  EXPECT_TRUE(r.targets.empty());
  int back = 0;
  for (const Event& e : r.events)
    back +=
        e.from == State::kConfirm && e.to == State::kSearch && e.outcome == Outcome::kNotPersistent;
  EXPECT_EQ(back, 3);  // once per view
  EXPECT_EQ(r.events.back().to, State::kDone);
}

// A flat orange leaf on the street (Σw), the kind of thing a camera detector mistakes for litter.
sim::Scene with_leaf(sim::Scene s, const Eigen::Vector3d& at) {
  sim::Primitive p;
  p.shape = sim::Shape::kBox;
  p.surface = sim::Surface::kLeaf;
  p.world_from_local_translation = at + Eigen::Vector3d(0, 0, 0.0012);
  p.size = {0.05, 0.03, 0.0012};
  p.colour = {0.8f, 0.25f, 0.02f};
  p.update_bound();
  s.primitives.insert(s.primitives.begin() + static_cast<std::ptrdiff_t>(s.first_dynamic), p);
  ++s.first_dynamic;
  return s;
}

TEST(Pipeline, StereoDropsAFlatDecoyBeforeTheLrfScansIt) {
  const Eigen::Vector3d leaf(1.4, 0.1, 0.0);
  for (const bool stereo : {false, true}) {
    Rig rig(with_leaf(testing::one_item_scene(0, 3.0, 1.5, 0.2), leaf));
    rig.decoy = leaf;
    rig.stereo = stereo;
    const PipelineRun r = rig.run();
    ASSERT_FALSE(r.targets.empty()) << "stereo " << stereo;  // the tracker holds the leaf
    EXPECT_EQ(r.targets[0].cause, FailureCause::kMisMeasured);
    int no_object = 0;
    for (const Event& e : r.events) no_object += e.outcome == Outcome::kNoObject;
    EXPECT_EQ(visits(r, State::kScan), !stereo) << "stereo " << stereo;
    EXPECT_EQ(no_object > 0, stereo);
  }
}

TEST(Pipeline, StereoLetsTheRealItemThrough) {
  Rig rig(testing::one_item_scene(0, 1.5, 0.2, 0.5));
  rig.stereo = true;
  const PipelineRun r = rig.run();
  ASSERT_EQ(rig.body.binned.size(), 1u);
  for (const Event& e : r.events) EXPECT_NE(e.outcome, Outcome::kNoObject);
}

TEST(Pipeline, ItemBehindTheRobotIsFoundAfterItTurns) {
  for (const double turn : {0.0, M_PI}) {
    Rig rig(testing::one_item_scene(0, -1.3, 0.2, 0.5));
    PipelineOptions o;
    o.search_turn_rad = turn;
    const PipelineRun r = rig.run(o);
    EXPECT_EQ(rig.body.binned.size(), turn != 0 ? 1u : 0u) << "turn " << turn;
    EXPECT_EQ(r.events.back().outcome, Outcome::kStreetClear);
  }
}

// Someone standing by the robot for good: the turn and the drive are cut short after the
// safety wait, the views are looked at from where it stopped, and the street ends clear.
TEST(Pipeline, ABlockedSearchMoveIsCutShortNotTheRun) {
  Rig rig(testing::one_item_scene(0, 1.4, 0.2, 0.2));
  rig.picked = true;  // the detector sees nothing
  rig.body.person_script = [](double t) { return t > 2.0; };
  PipelineOptions o;
  o.search_turn_rad = M_PI;
  o.max_seconds = 1000;
  const PipelineRun r = rig.run(o);
  EXPECT_EQ(r.events.back().outcome, Outcome::kStreetClear);
  EXPECT_EQ(r.frames, 6);  // the three views, and again after the (blocked) turn
  EXPECT_GT(r.safety_stops, 0);
}

TEST(Pipeline, NothingToFindEndsDoneAfterEveryView) {
  Rig rig(testing::one_item_scene(0, 1.4, 0.2, 0.2));
  rig.picked = true;  // the detector sees nothing
  const PipelineRun r = rig.run();
  EXPECT_TRUE(r.targets.empty());
  EXPECT_EQ(r.events.back().outcome, Outcome::kStreetClear);
  EXPECT_EQ(r.frames, 3);
}

}  // namespace
}  // namespace osr::pipeline

// --- on the simulated OSR-02 (sim::SimulatedRobot) with the robot module's methods -----------

#include "osr/pipeline/robot_methods.hpp"
#include "osr/robot/grasp_sort_safety.hpp"
#include "osr/sim/simulated_robot.hpp"

namespace osr::pipeline {
namespace {

struct SimRig {
  sim::SimulatedHead head;
  sim::SimulatedRobot body;
  int grasps = 0;
  double yaw_error_first_attempt = 0.0;

  explicit SimRig(sim::Scene scene)
      : head(std::move(scene), testing::small_head()), body(head, robot::RobotConfig{}) {}

  Eigen::Vector3d truth_robot() const {
    return geometry::inverse(head.world_from_robot()) * head.scene().litter[0].centre_world();
  }

  Methods methods() {
    Methods m;
    m.detect = [this](const cv::Mat& bgr) {
      std::vector<cv::Rect2d> boxes;
      if (!body.collected().empty() || body.held_object(robot::Side::kRight)) return boxes;
      const geometry::HeadPoint p =
          geometry::locate_robot_point(head.geometry(), head.angles(), truth_robot());
      if (p.left.ok() && bgr.cols == head.geometry().left_intrinsics.width)
        boxes.emplace_back(p.left.pixel.x() - 14, p.left.pixel.y() - 6, 28, 12);
      return boxes;
    };
    m.approach = approach_law(body.config());
    GraspSequence grasp = hand_eye_grasp();
    m.grasp = [this, grasp](robot::RobotBody& b, const cloud::BottlePosture& measured,
                            const SafetyGate& gate) {
      cloud::BottlePosture p = measured;
      if (grasps++ == 0) p.yaw += yaw_error_first_attempt;
      return grasp(b, p, gate);
    };
    m.person_near = person_check();
    return m;
  }

  PipelineRun run(const StageObserver& observer = {}) {
    PipelineOptions o;
    o.search_pans = {0.0, 0.5, -0.5};
    o.search_tilts = {0.436332};
    o.search_drives = 0;
    o.max_seconds = 300;
    o.scan_lines = 24;
    Pipeline p(head, body, methods(), o);
    if (observer) p.set_observer(observer);
    return p.run();
  }
};

TEST(PipelineOnSimulatedRobot, FullPickCyclePicksUpTheBottle) {
  SimRig rig(testing::one_item_scene(0, 1.5, 0.2, 0.5));
  const PipelineRun r = rig.run();
  ASSERT_EQ(rig.body.collected().size(), 1u);
  EXPECT_EQ(rig.body.collected()[0].object, 0);
  EXPECT_EQ(rig.body.collected()[0].bin, robot::Bin::kOther);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_TRUE(r.targets[0].collected);
  EXPECT_EQ(r.targets[0].grasp_attempts, 1);
  EXPECT_TRUE(rig.body.pedestrian_contacts().empty());
}

TEST(PipelineOnSimulatedRobot, WrongYawFailsTheGraspAndTheRetrySucceeds) {
  SimRig rig(testing::one_item_scene(0, 1.4, -0.1, -0.3));
  rig.yaw_error_first_attempt = 60.0 * M_PI / 180.0;
  const PipelineRun r = rig.run();
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_EQ(r.targets[0].grasp_attempts, 2);
  EXPECT_TRUE(r.targets[0].collected);
  ASSERT_EQ(rig.body.collected().size(), 1u);
}

TEST(PipelineOnSimulatedRobot, StandingBottleIsPickedUp) {
  SimRig rig(testing::one_item_scene(10, 1.4, 0.1, std::nan("")));  // hdpe500_milk, upright
  const PipelineRun r = rig.run();
  ASSERT_EQ(rig.body.collected().size(), 1u);
  EXPECT_EQ(rig.body.collected()[0].object, 0);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_TRUE(r.targets[0].collected);
}

// A standing 19 cm milk bottle at the grasp position: 20 cm above its centre is beyond the
// arm's reach there, so the hover comes down (still above its top) and the grasp holds it.
TEST(PipelineOnSimulatedRobot, StandingBottleAtTheGraspPositionIsGraspedFromALowerHover) {
  const robot::RobotConfig config;
  const Eigen::Vector2d g = config.grasp_position;
  sim::Scene scene = testing::one_item_scene(10, 0, 0, std::nan(""));
  SimRig probe(scene);
  const Eigen::Vector3d at = probe.head.world_from_robot() * Eigen::Vector3d(g.x(), g.y(), 0);
  SimRig rig(testing::one_item_scene(10, at.x(), at.y(), std::nan("")));
  const sim::LitterKind& kind = sim::litter_catalog().at(10);
  cloud::BottlePosture p;
  p.center = {g.x(), g.y(), kind.length / 2};
  p.length = kind.length;
  p.radius = kind.radius;
  p.standing = true;
  p.yaw = std::nan("");
  GraspSequenceOptions o;
  robot::HandTarget high{p.center + Eigen::Vector3d(0, 0, o.hover_m)};
  ASSERT_FALSE(robot::inverse_kinematics(config.right_arm, high).ok());  // what this is about
  const GraspResult r = hand_eye_grasp(o)(rig.body, p, [] { return true; });
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(rig.body.held_object(robot::Side::kRight), std::optional<int>(0));
}

TEST(PipelineOnSimulatedRobot, SteelCanGoesToTheCanBin) {
  SimRig rig(testing::one_item_scene(sim::kBottleKinds + 1, 1.3, 0.1, 0.4));
  rig.run();
  ASSERT_EQ(rig.body.collected().size(), 1u);
  EXPECT_EQ(rig.body.collected()[0].bin, robot::Bin::kSteelCans);
}

// The simulated robot, counting the arm motions started while a pedestrian (truth) stood
// within the safety distance of the safety scanner.
class WatchedBody : public robot::RobotBody {
 public:
  WatchedBody(sim::SimulatedRobot& body, sim::SimulatedHead& head) : b_(body), head_(head) {}
  const robot::RobotConfig& config() const override { return b_.config(); }
  robot::Pose2d odometry() const override { return b_.odometry(); }
  robot::Duration drive(double v, double w, robot::Duration d) override {
    return b_.drive(v, w, d);
  }
  void stop() override { b_.stop(); }
  robot::ArmJoints arm_joints(robot::Side s) const override { return b_.arm_joints(s); }
  std::optional<robot::Duration> move_arm(robot::Side s, const robot::ArmJoints& q) override {
    ++arm_moves;
    arm_moves_near += person_near();
    return b_.move_arm(s, q);
  }
  robot::Duration set_hand_opening(robot::Side s, double m) override {
    return b_.set_hand_opening(s, m);
  }
  double hand_opening(robot::Side s) const override { return b_.hand_opening(s); }
  cv::Mat grab_hand_eye(robot::Side s) override { return b_.grab_hand_eye(s); }
  double strain_gauge(robot::Side s) const override { return b_.strain_gauge(s); }
  bool magnetic(robot::Side s) const override { return b_.magnetic(s); }
  robot::Duration release_into_bin(robot::Side s, robot::Bin bin) override {
    return b_.release_into_bin(s, bin);
  }
  robot::SafetyScan safety_scan() override { return b_.safety_scan(); }

  bool person_near() const {
    const robot::Pose2d pose = b_.true_pose();
    const Eigen::Vector2d at = config().safety_scanner.position_in_robot;
    const Eigen::Vector2d scanner(pose.x + std::cos(pose.theta) * at.x(),
                                  pose.y + std::sin(pose.theta) * at.x());
    for (const sim::Pedestrian& p : head_.scene().pedestrians)
      if ((p.position(head::to_seconds(head_.now())) - scanner).norm() <
          config().safety_distance_m - 0.2)
        return true;
    return false;
  }
  int arm_moves = 0, arm_moves_near = 0;

 private:
  sim::SimulatedRobot& b_;
  sim::SimulatedHead& head_;
};

TEST(PipelineOnSimulatedRobot, PedestrianSteppingInStopsTheArm) {
  SimRig rig(testing::one_item_scene(0, 1.4, 0.2, 0.2, 1));
  WatchedBody watched(rig.body, rig.head);
  PipelineOptions o;
  o.search_pans = {0.0};
  o.search_tilts = {0.436332};
  o.search_drives = 0;
  o.scan_lines = 24;
  Pipeline p(rig.head, watched, rig.methods(), o);
  // Once the item is in reach, a pedestrian walks across 0.6 m in front of the robot.
  p.set_observer([&](const StageView& v) {
    sim::Pedestrian& walker = rig.head.scene().pedestrians[0];
    if (v.outcome != Outcome::kMeasuredInReach || walker.speed > 0) return;
    const robot::Pose2d pose = rig.body.true_pose();
    walker.x = pose.x + 0.6 * std::cos(pose.theta);
    walker.speed = 0.8;
    walker.y_min = -100;
    walker.y_max = 100;
    walker.y0 = pose.y - 1.0 - walker.speed * v.time_s;       // 1 m to the side now, walking in
    walker.walked = walker.anchor_s = walker.sidestep = 0.0;  // a fresh walk from here
    walker.pace = 1.0;
    rig.head.scene().set_time(v.time_s);
  });
  const PipelineRun r = p.run();
  EXPECT_GE(r.safety_stops, 1);
  bool stopped_in_grasp = false, cleared = false;
  for (const Event& e : r.events) {
    stopped_in_grasp |= e.kind == EventKind::kSafetyStop && e.from == State::kGrasp;
    cleared |= e.kind == EventKind::kSafetyClear && stopped_in_grasp;
  }
  EXPECT_TRUE(stopped_in_grasp);
  EXPECT_TRUE(cleared);
  EXPECT_GT(watched.arm_moves, 0);
  EXPECT_EQ(watched.arm_moves_near, 0);  // no arm motion began with the person near
  EXPECT_TRUE(rig.body.pedestrian_contacts().empty());
  ASSERT_EQ(rig.body.collected().size(), 1u);  // it resumed and finished
}

}  // namespace
}  // namespace osr::pipeline
