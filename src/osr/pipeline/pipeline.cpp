#include "osr/pipeline/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/core/error.hpp"
#include "osr/lrf/tilt_assembly.hpp"
#include "osr/pipeline/target_geometry.hpp"
#include "osr/robot/grasp_sort_safety.hpp"

namespace osr::pipeline {

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::kTransition:
      return "transition";
    case EventKind::kSafetyStop:
      return "safety_stop";
    case EventKind::kSafetyClear:
      return "safety_clear";
  }
  return "?";
}

namespace {

using WallClock = std::chrono::steady_clock;
constexpr double kDeg = M_PI / 180.0;

head::Duration seconds(double s) {
  return std::chrono::duration_cast<head::Duration>(std::chrono::duration<double>(s));
}

Eigen::Vector2d box_centre(const cv::Rect2d& b) {
  return {b.x + b.width / 2.0, b.y + b.height / 2.0};
}

double state_timeout(const StateTimeouts& t, State s) {
  switch (s) {
    case State::kSearch:
      return t.search_s;
    case State::kConfirm:
      return t.confirm_s;
    case State::kTrack:
      return t.track_s;
    case State::kScan:
      return t.scan_s;
    case State::kMeasure:
      return t.measure_s;
    case State::kApproach:
      return t.approach_s;
    case State::kGrasp:
      return t.grasp_s;
    default:
      return 1e9;
  }
}

}  // namespace

struct Pipeline::Impl {
  head::SensorHead& head;
  robot::RobotBody& body;
  Methods methods;
  PipelineOptions o;
  StageObserver observer;

  State state = State::kSearch;
  double state_started_s = 0.0;
  TargetAttempts attempts;
  PipelineRun run;

  // SEARCH
  std::size_t view = 0;
  int drives = 0;
  bool turned = false;       // looked behind at this place
  bool sweep_round = false;  // this round of the views is swept by the LRF too (kEmptyRound)
  // Targets dealt with: where (odometry frame), whether collected, when it ended, how often
  // it was pursued.
  struct DealtWith {
    Eigen::Vector2d at;
    bool collected = false;
    double ended_s = 0.0;
    int pursuits = 1;
  };
  std::vector<DealtWith> dealt_with;
  // CONFIRM / TRACK
  std::unique_ptr<vision::TrackLoop> loop;
  int confirm_frames = 0;
  int target = -1;  // index into run.targets
  std::optional<cv::Rect2d> box;
  cv::Mat left, hand_eye;
  head::StereoFrame pair;  // the last grab (with its angles), for Methods::stereo
  robot::SafetyScan safety;
  // SCAN / MEASURE
  PointGrid grid;
  std::vector<std::uint32_t> labels;
  int approach_legs = 0;
  bool in_person_stop = false;

  Impl(head::SensorHead& h, robot::RobotBody& b, Methods m, const PipelineOptions& opt)
      : head(h), body(b), methods(std::move(m)), o(opt) {
    run.path.push_back(body.odometry());
  }

  double now_s() const { return head::to_seconds(head.now()); }
  bool timed_out() const { return now_s() - state_started_s > state_timeout(o.timeouts, state); }
  TargetRecord* current() { return target >= 0 ? &run.targets[target] : nullptr; }

  void log(EventKind kind, Outcome outcome, State to, std::string reason) {
    run.events.push_back({kind, now_s(), state, to, outcome, std::move(reason), target});
  }

  // --- safety ------------------------------------------------------------------------------
  // Stops drive and arms while a person is near; false when the wait ran out.
  bool wait_until_clear() {
    robot::RobotConfig guard = body.config();
    guard.safety_distance_m += o.safety_margin_m;
    robot::RobotConfig resume = guard;
    resume.safety_distance_m += o.resume_margin_m;
    double waited = 0.0, clear_for = 0.0;
    for (;;) {
      safety = body.safety_scan();
      if (!methods.person_near(safety, in_person_stop ? resume : guard)) {
        if (!in_person_stop || clear_for >= o.resume_hold_s) break;
        clear_for += o.safety_wait_s;
      } else {
        clear_for = 0.0;
        if (!in_person_stop) {
          body.stop();
          in_person_stop = true;
          ++run.safety_stops;
          log(EventKind::kSafetyStop, Outcome::kTimeout, state,
              "person within the safety distance");
        }
      }
      if (waited >= o.max_safety_wait_s) return false;
      head.wait(seconds(o.safety_wait_s));
      waited += o.safety_wait_s;
    }
    if (in_person_stop) {
      in_person_stop = false;
      log(EventKind::kSafetyClear, Outcome::kTimeout, state, "clear again; resume");
    }
    return true;
  }

  // A target that ended: a place not to pursue again (or not before revisit_after_s).
  void remember(const TargetRecord& t) {
    for (DealtWith& d : dealt_with)
      if ((d.at - t.centre_odom).norm() < o.ignore_radius_m) {
        d = {t.centre_odom, d.collected || t.collected, now_s(), d.pursuits + 1};
        return;
      }
    dealt_with.push_back({t.centre_odom, t.collected, now_s(), 1});
  }

  // --- frames and detections -----------------------------------------------------------
  double sensor_wall_s = 0.0;  // in the head's grabs and scans so far
  double since(WallClock::time_point t0) const {
    return std::chrono::duration<double>(WallClock::now() - t0).count();
  }

  cv::Mat grab() {
    const auto t0 = WallClock::now();
    pair = head.grab_stereo();
    sensor_wall_s += since(t0);
    ++run.frames;
    left = pair.left;
    return pair.left;
  }

  std::optional<Eigen::Vector2d> ground_odom(const cv::Rect2d& b) {
    const auto p = ground_point(head.geometry(), head.angles(), box_centre(b), o.target_height_m);
    if (!p) return std::nullopt;
    return odom_from_robot(body.odometry(), p->head<2>());
  }

  // Whether a place (odometry frame) is within range and not a target already dealt with.
  bool worth_pursuing(const Eigen::Vector2d& g) const {
    if (robot_from_odom(body.odometry(), g).norm() > o.max_target_range_m) return false;
    return std::none_of(dealt_with.begin(), dealt_with.end(), [&](const DealtWith& d) {
      return (d.at - g).norm() < o.ignore_radius_m && (d.collected || !due_again(d));
    });
  }
  bool due_again(const DealtWith& d) const {
    return d.pursuits <= o.max_revisits && now_s() - d.ended_s >= o.revisit_after_s;
  }
  // Whether `at` is a target given up and not yet due for a revisit.
  bool given_up_at(const Eigen::Vector2d& at) const {
    return std::any_of(dealt_with.begin(), dealt_with.end(), [&](const DealtWith& d) {
      return !d.collected && (d.at - at).norm() < o.ignore_radius_m && !due_again(d);
    });
  }

  // Detections on a frame that are not targets already dealt with, and within range.
  std::vector<cv::Rect2d> fresh(const std::vector<cv::Rect2d>& boxes) {
    std::vector<cv::Rect2d> keep;
    for (const cv::Rect2d& b : boxes) {
      const auto g = ground_odom(b);
      if (g && worth_pursuing(*g)) keep.push_back(b);
    }
    return keep;
  }

  // A tilt sweep of `lines` lines over ±half (rad) around tilt `beta` at pan `alpha`, into grid.
  void sweep_into_grid(double alpha, double beta, double half, int lines) {
    const auto& tilt = head.geometry().kinematics.tilt;
    head::TiltSweep sweep;
    sweep.beta_start = std::clamp(beta - half, tilt.min_angle, tilt.max_angle);
    sweep.beta_end = std::clamp(beta + half, tilt.min_angle, tilt.max_angle);
    sweep.lines = lines;
    geometry::MotorAngles start = head.angles();
    start.alpha = alpha;
    start.beta = sweep.beta_start;
    start.gamma = 0.0;
    head.move_to(start);
    const auto t0 = WallClock::now();
    const lrf::RawTiltScan raw = head::tilt_scan(head, sweep);
    sensor_wall_s += since(t0);
    grid = lrf::assemble_tilt_scan(raw, head.geometry().kinematics, head.urg());
    labels.clear();
  }

  // A new target, pursued from now on.
  void start_target() {
    run.targets.emplace_back();
    target = static_cast<int>(run.targets.size()) - 1;
    current()->started_s = now_s();
    approach_legs = 0;
  }

  // The LRF swept over the view `frame` was grabbed at (angles `a`); a fresh detection that a
  // body of the sweep confirms becomes the target, at that body's centre.
  bool found_by_sweep(const cv::Mat& frame, const geometry::MotorAngles& a) {
    sweep_into_grid(a.alpha, a.beta, o.search_sweep_half_deg * kDeg, o.search_sweep_lines);
    head.move_to(a);
    for (const ScanDetection& d : methods.detect_with_scan(frame, grid, a)) {
      if (!d.centre_robot) continue;
      const Eigen::Vector2d g = odom_from_robot(body.odometry(), d.centre_robot->head<2>());
      if (!worth_pursuing(g)) continue;
      box = d.box;
      start_target();
      current()->track_point = *d.centre_robot;
      current()->centre_odom = g;
      return true;
    }
    return false;
  }

  // --- the states' work ----------------------------------------------------------------
  Outcome search() {
    const std::size_t views = o.search_pans.size() * o.search_tilts.size();
    if (view >= views) {
      view = 0;
      if (o.lrf_search == LrfSearch::kEmptyRound && methods.detect_with_scan && !sweep_round &&
          drives >= o.search_drives) {
        // Every view came back empty to the camera and the drives on are used up: once more
        // with the LRF before the street counts as clear.
        sweep_round = true;
      } else if (o.search_turn_rad != 0 && !turned && !o.sensing_only) {
        // Every view came back empty: look behind before the street counts as clear here
        // (the views see about 210° around the heading; after the approaches the litter
        // left may lie behind the robot). This move and the drive on below may be cut short
        // by someone near past the safety wait: the views are then looked at from where the
        // robot stopped (ending the run there lost the street's rest).
        turned = true;
        sweep_round = false;
        turn_in_place(o.search_turn_rad);
      } else {
        if (drives >= o.search_drives) return Outcome::kStreetClear;
        ++drives;
        turned = false;
        sweep_round = false;
        drive_straight(o.search_drive_m);
      }
    }
    geometry::MotorAngles a = head.angles();
    a.alpha = o.search_pans[view % o.search_pans.size()];
    a.beta = o.search_tilts[view / o.search_pans.size()];
    ++view;
    head.move_to(a);
    const cv::Mat frame = grab();
    const auto boxes = fresh(methods.detect(frame));
    box.reset();
    if (boxes.empty()) {
      const bool sweep =
          methods.detect_with_scan && (o.lrf_search == LrfSearch::kEveryView ||
                                       (o.lrf_search == LrfSearch::kEmptyRound && sweep_round));
      if (sweep && found_by_sweep(frame, a)) return Outcome::kFoundByScan;
      return Outcome::kNothingFound;
    }
    box = boxes.front();
    --view;  // look here again after a candidate that does not persist
    return Outcome::kDetected;
  }

  Outcome confirm() {
    auto detector = [this](const cv::Mat& bgr) { return fresh(methods.detect(bgr)); };
    loop = std::make_unique<vision::TrackLoop>(detector, o.track);
    const auto t_wall = WallClock::now();
    const double t_sim = now_s();
    Outcome out = Outcome::kNotPersistent;
    for (int i = 0; i < o.confirm_max_frames; ++i) {
      const vision::LoopFrame f = loop->step(grab());
      ++run.tracking_frames;
      box = f.box;
      if (f.state == vision::LoopState::kTrack && f.box) {
        out = Outcome::kConfirmed;
        break;
      }
      if (timed_out()) {
        out = Outcome::kTimeout;
        break;
      }
    }
    run.tracking_wall_s += std::chrono::duration<double>(WallClock::now() - t_wall).count();
    run.tracking_sim_s += now_s() - t_sim;
    if (out == Outcome::kNotPersistent) ++view;  // this view's candidate did not hold
    if (out == Outcome::kConfirmed) start_target();
    return out;
  }

  Outcome track() {
    const auto t_wall = WallClock::now();
    const double t_sim = now_s();
    Outcome out = Outcome::kLost;
    std::optional<Eigen::Vector3d> point;
    for (int move = 0; box && move <= o.max_centring_moves; ++move) {
      point = ground_point(head.geometry(), head.angles(), box_centre(*box), o.target_height_m);
      if (!point) break;
      const Eigen::Vector2d c = box_centre(*box);
      const auto& k = head.geometry().left_intrinsics;
      if (std::hypot(c.x() - k.cx, c.y() - k.cy) < o.centred_px || move == o.max_centring_moves) {
        out = Outcome::kLocated;
        break;
      }
      // Centre the target, then follow it from where it is expected in the new view.
      head.move_to(look_at(head.geometry(), head.angles(), *point));
      const cv::Mat frame = grab();
      ++run.tracking_frames;
      const geometry::HeadPoint hp =
          geometry::locate_robot_point(head.geometry(), head.angles(), *point);
      if (!hp.left.ok()) break;
      const cv::Rect2d expected(hp.left.pixel.x() - box->width / 2,
                                hp.left.pixel.y() - box->height / 2, box->width, box->height);
      const cv::Rect2d inside = expected & cv::Rect2d(0, 0, frame.cols, frame.rows);
      if (inside.area() < 0.5 * expected.area()) break;
      vision::LoopFrame f = loop->start(frame, inside);
      f = loop->step(grab());
      ++run.tracking_frames;
      if (!f.box || f.state == vision::LoopState::kLost) break;
      box = f.box;
      if (timed_out()) {
        out = Outcome::kTimeout;
        break;
      }
    }
    run.tracking_wall_s += std::chrono::duration<double>(WallClock::now() - t_wall).count();
    run.tracking_sim_s += now_s() - t_sim;
    // Within the stereo range the cameras look first: nothing standing out of the floor in
    // the box (a leaf, a paper, a shadow) is not worth a tilt sweep.
    if (out == Outcome::kLocated && methods.stereo && box &&
        point->head<2>().norm() <= o.stereo_range_m && !methods.stereo(pair, *box))
      out = Outcome::kNoObject;
    if (out == Outcome::kLocated || out == Outcome::kNoObject) {
      current()->track_point = *point;
      current()->centre_odom = odom_from_robot(body.odometry(), point->head<2>());
    }
    return out;
  }

  // Where the target is now, Σr (from its last known place in the odometry frame).
  Eigen::Vector3d target_in_robot() {
    const Eigen::Vector2d xy = robot_from_odom(body.odometry(), current()->centre_odom);
    return {xy.x(), xy.y(), o.target_height_m};
  }

  Outcome scan() {
    const Eigen::Vector3d p = target_in_robot();
    const geometry::MotorAngles aim = lrf_aim(head.geometry(), p);
    const double half = (attempts.fine_scan ? o.fine_half_deg : o.scan_half_deg) * kDeg;
    sweep_into_grid(aim.alpha, aim.beta, half, o.scan_lines);
    return timed_out() ? Outcome::kTimeout : Outcome::kScanned;
  }

  Outcome measure() {
    const cloud::ScanMeasurement m = cloud::measure_scan(grid, o.measure);
    labels = m.labels;
    const Eigen::Vector3d expected = target_in_robot();
    const cloud::BottlePosture* best = nullptr;
    double best_d = o.agree_m;
    for (const cloud::ScanObject& ob : m.objects) {
      const double d = (ob.posture.center.head<2>() - expected.head<2>()).norm();
      if (d < best_d) best_d = d, best = &ob.posture;
    }
    if (!best) return Outcome::kDisagrees;
    // The track may have drifted onto an item given up a moment ago (collected places are
    // not: what the LRF measures there now is another object).
    const Eigen::Vector2d at = odom_from_robot(body.odometry(), best->center.head<2>());
    if (given_up_at(at)) return Outcome::kDealtWith;
    TargetRecord& t = *current();
    t.posture = *best;
    t.measured_from = body.odometry();
    t.centre_odom = odom_from_robot(t.measured_from, best->center.head<2>());
    const Eigen::Vector2d goal = body.config().grasp_position;
    if ((best->center.head<2>() - goal).norm() < o.in_reach_m) return Outcome::kMeasuredInReach;
    if (++approach_legs > o.max_approach_legs) return Outcome::kOutOfReach;
    return Outcome::kMeasuredFar;
  }

  // Turns in place by `angle` rad (SEARCH's look behind), stopping for people; false when cut
  // short (someone near past max_safety_wait_s, or not done within the approach's limit).
  bool turn_in_place(double angle) {
    const double deadline = now_s() + o.timeouts.approach_s;
    double done = 0.0, last = body.odometry().theta;
    const double rate = std::copysign(0.5 * body.config().base.max_turn_rad_s, angle);
    while (std::abs(done) < std::abs(angle)) {
      if (!wait_until_clear() || now_s() > deadline) return false;
      const double left = std::abs(angle) - std::abs(done);
      const double step = std::min(o.approach_step_s, left / std::abs(rate));
      body.drive(0.0, rate, seconds(std::max(step, 0.02)));
      const double theta = body.odometry().theta;
      done += std::remainder(theta - last, 2 * M_PI);
      last = theta;
      run.path.push_back(body.odometry());
    }
    body.stop();
    return true;
  }

  // Drives forward `distance` m (SEARCH's move on), stopping for people.
  bool drive_straight(double distance) {
    const robot::Pose2d start = body.odometry();
    const double deadline = now_s() + o.timeouts.approach_s;
    while (std::hypot(body.odometry().x - start.x, body.odometry().y - start.y) < distance) {
      if (!wait_until_clear() || now_s() > deadline) return false;
      body.drive(0.5 * body.config().base.max_speed_m_s, 0.0, seconds(o.approach_step_s));
      run.path.push_back(body.odometry());
    }
    body.stop();
    return true;
  }

  Outcome approach() {
    const Eigen::Vector2d grasp = body.config().grasp_position;
    // A long way: stop leg_m short for a re-measure on the way.
    const Eigen::Vector2d start = target_in_robot().head<2>();
    const double far = (start - grasp).norm();
    const Eigen::Vector2d goal =
        far > o.leg_m ? Eigen::Vector2d(grasp + (start - grasp) * (o.leg_stop_m / far)) : grasp;
    for (;;) {
      if (!wait_until_clear() || timed_out()) return Outcome::kTimeout;
      const Eigen::Vector3d p = target_in_robot();
      // Keep the head on the target (the track's view while driving).
      head.move_to(look_at(head.geometry(), head.angles(), p));
      const DriveCommand cmd = methods.approach(p.head<2>(), goal);
      if (cmd.arrived || (p.head<2>() - goal).norm() < o.arrive_m) break;
      body.drive(cmd.v, cmd.omega, seconds(o.approach_step_s));
      run.path.push_back(body.odometry());
    }
    body.stop();
    const Eigen::Vector3d p = target_in_robot();
    head.move_to(look_at(head.geometry(), head.angles(), p));
    grab();
    // The target where it should be in this view (the monitor's box).
    const geometry::HeadPoint hp = geometry::locate_robot_point(head.geometry(), head.angles(), p);
    if (box && hp.left.ok())
      box = cv::Rect2d(hp.left.pixel.x() - box->width, hp.left.pixel.y() - box->height,
                       2 * box->width, 2 * box->height);
    return Outcome::kArrived;
  }

  Outcome grasp() {
    SafetyGate gate = [this] { return wait_until_clear(); };
    if (!gate()) return Outcome::kTimeout;
    const GraspResult r = methods.grasp(body, *current()->posture, gate);
    hand_eye = r.hand_eye;
    ++current()->grasp_attempts;
    if (!r.reached) return Outcome::kOutOfReach;
    return timed_out() ? Outcome::kTimeout : Outcome::kGraspDone;
  }

  Outcome check() {
    if (robot::grasp_confirmed(body.config(), body.strain_gauge(robot::Side::kRight)))
      return Outcome::kHeld;
    body.set_hand_opening(robot::Side::kRight, body.config().right_arm.hand_max_opening_m);
    return Outcome::kNotHeld;
  }

  Outcome sort() {
    const robot::Bin bin = robot::sort_bin(body.magnetic(robot::Side::kRight));
    wait_until_clear();
    body.release_into_bin(robot::Side::kRight, bin);
    current()->bin = bin;
    return Outcome::kSorted;
  }

  Outcome work() {
    switch (state) {
      case State::kSearch:
        return search();
      case State::kConfirm:
        return confirm();
      case State::kTrack:
        return track();
      case State::kScan:
        return scan();
      case State::kMeasure:
        return measure();
      case State::kApproach:
        return approach();
      case State::kGrasp:
        return grasp();
      case State::kCheck:
        return check();
      case State::kSort:
        return sort();
      case State::kDone:
        break;
    }
    return Outcome::kTimeout;
  }

  void notify(State s, Outcome out) {
    if (!observer) return;
    StageView v;
    v.state = s;
    v.outcome = out;
    v.time_s = now_s();
    v.left = &left;
    v.box = box;
    v.hand_eye = &hand_eye;
    v.safety = &safety;
    v.grid = &grid;
    v.labels = &labels;
    v.path = &run.path;
    v.target = target >= 0 ? &run.targets[target] : nullptr;
    v.target_index = target;
    v.odometry = body.odometry();
    observer(v);
  }

  bool step() {
    if (state == State::kDone) return false;
    if (now_s() >= o.max_seconds) {
      run.time_limit = true;
      log(EventKind::kTransition, Outcome::kTimeout, State::kDone, "time limit of the run");
      state = State::kDone;
      return false;
    }
    const State s = state;
    const auto t_wall = WallClock::now();
    const double t_sim = now_s();
    const double sensor0 = sensor_wall_s;
    const Outcome out = work();
    StageTiming& timing = run.timing[s];
    timing.wall_s += since(t_wall);
    timing.sensor_wall_s += sensor_wall_s - sensor0;
    timing.sim_s += now_s() - t_sim;
    ++timing.runs;
    Decision d = decide(s, out, attempts, o.retries);
    const bool not_executed =
        o.sensing_only && current() && (d.next == State::kApproach || d.next == State::kGrasp);
    if (not_executed)
      d = {State::kSearch,
           std::string(to_string(d.next)) + " not executed: the data is recorded (sensing only)"};
    log(EventKind::kTransition, out, d.next, d.reason);
    const bool target_ends =
        current() && (d.collected || d.gave_up != FailureCause::kNone || not_executed);
    if (target_ends) {
      TargetRecord* t = current();
      t->not_executed = not_executed;
      t->collected = d.collected;
      t->cause = d.gave_up;
      t->rescans = attempts.rescans;
      t->ended_s = now_s();
      remember(*t);
    }
    notify(s, out);
    if (target_ends) {
      target = -1;
      hand_eye = cv::Mat();
      // Searching starts over from the first view where the robot now stands.
      view = 0;
      drives = 0;
      turned = false;
      sweep_round = false;
    }
    if (d.next == State::kSearch && s != State::kSearch) box.reset();
    if (d.next != s) state_started_s = now_s();
    state = d.next;
    return state != State::kDone;
  }
};

Pipeline::Pipeline(head::SensorHead& head, robot::RobotBody& body, Methods methods,
                   const PipelineOptions& options) {
  require_valid(options, "Pipeline");
  OSR_CHECK(methods.detect && methods.approach && methods.grasp && methods.person_near,
            "every method of the pipeline must be set");
  impl_ = std::make_unique<Impl>(head, body, std::move(methods), options);
}

Pipeline::~Pipeline() = default;

bool Pipeline::step() { return impl_->step(); }

const PipelineRun& Pipeline::run() {
  const auto t0 = WallClock::now();
  const double s0 = impl_->now_s();
  while (impl_->step()) {
  }
  impl_->run.wall_s = std::chrono::duration<double>(WallClock::now() - t0).count();
  impl_->run.sim_s = impl_->now_s() - s0;
  return impl_->run;
}

void Pipeline::set_observer(StageObserver observer) { impl_->observer = std::move(observer); }
State Pipeline::state() const { return impl_->state; }
const PipelineRun& Pipeline::result() const { return impl_->run; }

const char* to_string(LrfSearch mode) {
  switch (mode) {
    case LrfSearch::kOff:
      return "off";
    case LrfSearch::kEmptyRound:
      return "empty_round";
    case LrfSearch::kEveryView:
      return "every_view";
  }
  return "?";
}

std::optional<LrfSearch> lrf_search_from_string(const std::string& name) {
  for (LrfSearch m : {LrfSearch::kOff, LrfSearch::kEmptyRound, LrfSearch::kEveryView})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

std::string StateTimeouts::validate() const {
  for (double t : {search_s, confirm_s, track_s, scan_s, measure_s, approach_s, grasp_s})
    if (!(t > 0)) return "every state timeout must be > 0 s";
  return {};
}

std::string PipelineOptions::validate() const {
  if (std::string bad = retries.validate(); !bad.empty()) return "retries: " + bad;
  if (std::string bad = timeouts.validate(); !bad.empty()) return "timeouts: " + bad;
  if (std::string bad = track.validate(); !bad.empty()) return "track: " + bad;
  if (std::string bad = measure.validate(); !bad.empty()) return "measure: " + bad;
  if (search_pans.empty() || search_tilts.empty())
    return "search_pans and search_tilts must not be empty";
  if (search_drives < 0) return "search_drives must be >= 0";
  if (!std::isfinite(search_turn_rad)) return "search_turn_rad must be finite";
  if (search_sweep_lines < 2 || !(search_sweep_half_deg > 0))
    return "search_sweep_lines must be >= 2 and search_sweep_half_deg > 0";
  if (max_revisits < 0 || !(revisit_after_s >= 0))
    return "max_revisits and revisit_after_s must be >= 0";
  if (confirm_max_frames < 1) return "confirm_max_frames must be >= 1";
  if (max_centring_moves < 0) return "max_centring_moves must be >= 0";
  if (scan_lines < 2) return "scan_lines must be >= 2";
  if (!(scan_half_deg > 0 && fine_half_deg > 0)) return "scan half widths must be > 0";
  if (!(agree_m > 0 && in_reach_m > 0 && arrive_m > 0 && leg_m > 0))
    return "agree_m, in_reach_m, arrive_m and leg_m must be > 0";
  if (!(leg_stop_m > 0 && leg_stop_m < leg_m)) return "leg_stop_m must lie in (0, leg_m)";
  if (!(safety_margin_m >= 0 && resume_margin_m >= 0 && resume_hold_s >= 0))
    return "safety_margin_m, resume_margin_m and resume_hold_s must be >= 0";
  if (!(approach_step_s > 0 && safety_wait_s > 0 && max_safety_wait_s >= 0))
    return "approach_step_s and safety_wait_s must be > 0";
  if (!(max_seconds > 0)) return "max_seconds must be > 0";
  if (max_approach_legs < 1) return "max_approach_legs must be >= 1";
  if (!(stereo_range_m >= 0)) return "stereo_range_m must be >= 0";
  if (!(target_height_m >= 0)) return "target_height_m must be >= 0";
  return {};
}

}  // namespace osr::pipeline
