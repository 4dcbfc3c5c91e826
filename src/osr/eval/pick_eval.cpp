#include "osr/eval/pick_eval.hpp"

#include <cmath>
#include <limits>

#include "osr/core/error.hpp"
#include "osr/eval/detect_cascade.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/io/head_config.hpp"
#include "osr/pipeline/stereo_check.hpp"
#include "osr/sim/litter_catalog.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/simulated_head.hpp"
#include "osr/sim/simulated_robot.hpp"
#include "osr/vision/lrf_fusion.hpp"

namespace osr::eval {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

double yaw_difference_deg(double a, double b) {  // mod 180°
  return std::abs(std::remainder(a - b, M_PI)) * kRadToDeg;
}

Eigen::Vector3d world_from_robot(const robot::Pose2d& pose, const Eigen::Vector3d& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y(), p.z()};
}

PickSummary summarise(const PickSceneResult& r, const sim::SimulatedRobot& body) {
  PickSummary s;
  s.scenes = 1;
  s.present = static_cast<int>(r.items.size());
  double pos_sum = 0, yaw_sum = 0;
  int yaws = 0;
  for (const PickItem& it : r.items) {
    s.collected += it.collected;
    s.mis_sorted += it.mis_sorted;
    if (!it.collected) ++s.failures[it.failure];
    if (it.position_error_m) {
      ++s.measured;
      pos_sum += *it.position_error_m;
      s.max_position_error_m = std::max(s.max_position_error_m, *it.position_error_m);
    }
    if (it.yaw_error_deg) {
      ++yaws;
      yaw_sum += *it.yaw_error_deg;
      s.max_yaw_error_deg = std::max(s.max_yaw_error_deg, *it.yaw_error_deg);
    }
  }
  for (const pipeline::Event& e : r.run.events) {
    s.grasp_attempts += e.outcome == pipeline::Outcome::kGraspDone;
    s.grasps_held += e.outcome == pipeline::Outcome::kHeld;
  }
  s.mean_position_error_m = s.measured ? pos_sum / s.measured : 0.0;
  s.mean_yaw_error_deg = yaws ? yaw_sum / yaws : 0.0;
  s.safety_stops = r.run.safety_stops;
  for (const sim::PedestrianContact& c : body.pedestrian_contacts()) {
    ++s.pedestrian_contacts;
    s.contacts_while_moving += c.robot_moving;
  }
  s.protective_stops = body.protective_stops();
  s.sim_seconds = r.run.sim_s;
  s.wall_seconds = r.run.wall_s;
  s.collected_ratio = s.present ? static_cast<double>(s.collected) / s.present : 1.0;
  s.grasp_success_rate =
      s.grasp_attempts ? static_cast<double>(s.grasps_held) / s.grasp_attempts : 0.0;
  s.mean_seconds_per_item = s.collected ? s.sim_seconds / s.collected : 0.0;
  return s;
}

}  // namespace

vision::BoxDetector cascade_detector(const vision::LitterCascadeModel& cascade,
                                     double min_confidence) {
  vision::CascadeOptions options = cascade.options;
  options.min_confidence = min_confidence;
  return [&cascade, options](const cv::Mat& bgr) {
    std::vector<cv::Rect2d> boxes;
    for (const vision::LitterDetection& d :
         vision::detect_litter(bgr, cascade.verifier, options, &cascade.refiner))
      boxes.push_back(d.box);
    return boxes;
  };
}

pipeline::ScanDetector cascade_scan_detector(const vision::LitterCascadeModel& cascade,
                                             double min_confidence,
                                             const geometry::HeadGeometry& geometry) {
  vision::CascadeOptions options = cascade.options;
  options.min_confidence = min_confidence;
  return [&cascade, &geometry, options](const cv::Mat& bgr, const PointGrid& scan,
                                        const geometry::MotorAngles& angles) {
    const auto bodies = measured_bodies(scan, geometry);
    std::vector<pipeline::ScanDetection> out;
    for (const vision::FusedDetection& f : vision::detect_litter_fused(
             bgr, cascade.verifier, options, bodies, scan, geometry, angles))
      out.push_back({f.detection.box, f.centre_robot});
    return out;
  };
}

pipeline::PipelineOptions PickOptions::default_pick_pipeline() {
  pipeline::PipelineOptions o;
  // The cascade works on whole frames (its proposals assume the frame's scale).
  o.track.detect_near_track = false;
  o.search_drives = 2;
  o.search_turn_rad = M_PI;
  o.lrf_search = pipeline::LrfSearch::kEmptyRound;
  return o;
}

std::string PickOptions::validate() const {
  if (std::string bad = pipeline.validate(); !bad.empty()) return "pipeline: " + bad;
  if (std::string bad = grasp.validate(); !bad.empty()) return "grasp: " + bad;
  if (!(max_seconds > 0)) return "max_seconds must be > 0";
  if (!(match_radius_m > 0)) return "match_radius_m must be > 0";
  if (!(min_confidence >= 0 && min_confidence <= 1)) return "min_confidence must lie in [0, 1]";
  return {};
}

std::string PickEvalOptions::validate() const {
  if (scenes < 1) return "scenes must be >= 1";
  return pick.validate();
}

PickSceneResult run_pick_scene(std::uint64_t seed, const vision::LitterCascadeModel& cascade,
                               const PickOptions& o, const PickObserver& observer) {
  require_valid(o, "run_pick_scene");
  OSR_CHECK(cascade.verifier.trained(), "run_pick_scene needs a trained cascade verifier");
  sim::SceneOptions so;
  so.light = seed % 2 ? sim::Light::kSunny : sim::Light::kOvercast;
  sim::SimulatedHeadOptions ho;
  ho.seed = seed;
  static const geometry::HeadGeometry geo = io::default_head_geometry();
  sim::SimulatedHead head(sim::make_street_scene(seed, so), geo, {}, ho);
  head.move_to(geometry::kStandardHeadAngles);
  sim::SimulatedRobotOptions ro;
  ro.seed = seed;
  sim::SimulatedRobot body(head, robot::RobotConfig{}, ro);

  pipeline::Methods m;
  m.detect = cascade_detector(cascade, o.min_confidence);
  m.detect_with_scan = cascade_scan_detector(cascade, o.min_confidence, geo);
  if (o.stereo_check) m.stereo = pipeline::stereo_check(geo);
  m.approach = pipeline::approach_law(body.config());
  m.grasp = pipeline::hand_eye_grasp(o.grasp);
  m.person_near = pipeline::person_check();
  pipeline::PipelineOptions po = o.pipeline;
  po.max_seconds = o.max_seconds;
  pipeline::Pipeline p(head, body, std::move(m), po);
  std::map<int, robot::Pose2d> truth_pose;  // target → true pose when it was located/measured
  p.set_observer([&](const pipeline::StageView& v) {
    if (v.target_index >= 0 &&
        (v.outcome == pipeline::Outcome::kLocated || v.state == pipeline::State::kMeasure))
      truth_pose[v.target_index] = body.true_pose();
    if (observer) observer(v);
  });

  PickSceneResult r;
  r.seed = seed;
  // The truth before the run: collected items leave the street.

  const sim::Scene& scene = head.scene();
  for (std::size_t k = 0; k < scene.litter.size(); ++k) {
    const sim::LitterObject& ob = scene.litter[k];
    const sim::LitterKind& kind = sim::litter_catalog().at(ob.kind);
    PickItem it;
    it.object = static_cast<int>(k);
    it.cls = sim::to_string(kind.cls);
    it.kind = kind.name;
    it.steel = ob.kind == sim::kBottleKinds + 1;
    it.true_centre = ob.centre_world();
    it.standing = ob.standing;
    it.true_yaw = ob.standing ? std::numeric_limits<double>::quiet_NaN()
                              : std::atan2(ob.axis_world.y(), ob.axis_world.x());
    r.items.push_back(it);
  }
  r.run = p.run();

  // Targets → items: the nearest item to where the target was measured (or located).
  for (std::size_t i = 0; i < r.run.targets.size(); ++i) {
    const pipeline::TargetRecord& t = r.run.targets[i];
    const auto pose = truth_pose.find(static_cast<int>(i));
    if (pose == truth_pose.end()) continue;
    std::optional<Eigen::Vector3d> p_robot =
        t.posture ? std::optional<Eigen::Vector3d>(t.posture->center) : t.track_point;
    if (!p_robot) continue;
    const Eigen::Vector3d w = world_from_robot(pose->second, *p_robot);
    PickItem* best = nullptr;
    double best_d = o.match_radius_m;
    for (PickItem& it : r.items) {
      const double d = (it.true_centre.head<2>() - w.head<2>()).norm();
      if (d < best_d) best_d = d, best = &it;
    }
    if (!best) continue;
    best->target = static_cast<int>(i);
    best->grasp_attempts += t.grasp_attempts;
    best->started_s = t.started_s;
    best->ended_s = t.ended_s;
    best->failure =
        t.cause == pipeline::FailureCause::kNone ? "timeout" : pipeline::to_string(t.cause);
    if (t.posture) {
      best->measured_centre = w;
      best->position_error_m = (w - best->true_centre).norm();
      if (!t.posture->standing && !best->standing && std::isfinite(t.posture->yaw)) {
        best->measured_yaw = t.posture->yaw + pose->second.theta;
        best->yaw_error_deg = yaw_difference_deg(*best->measured_yaw, best->true_yaw);
      }
    }
  }
  for (const sim::CollectedItem& c : body.collected()) {
    PickItem& it = r.items.at(c.object);
    it.collected = true;
    it.failure.clear();
    it.bin = c.bin;
    it.mis_sorted = c.bin != (it.steel ? robot::Bin::kSteelCans : robot::Bin::kOther);
    it.ended_s = c.time_s;
  }
  for (PickItem& it : r.items)
    if (!it.collected && it.target < 0) it.failure = "not_detected";
  r.summary = summarise(r, body);
  r.contacts = body.pedestrian_contacts();
  return r;
}

void accumulate(PickSummary& t, const PickSummary& s) {
  const int measured = t.measured + s.measured;
  if (measured > 0)
    t.mean_position_error_m =
        (t.mean_position_error_m * t.measured + s.mean_position_error_m * s.measured) / measured;
  // Yaw means are weighted by the measured counts too (close enough: lying items dominate).
  if (measured > 0)
    t.mean_yaw_error_deg =
        (t.mean_yaw_error_deg * t.measured + s.mean_yaw_error_deg * s.measured) / measured;
  t.measured = measured;
  t.max_position_error_m = std::max(t.max_position_error_m, s.max_position_error_m);
  t.max_yaw_error_deg = std::max(t.max_yaw_error_deg, s.max_yaw_error_deg);
  t.scenes += s.scenes;
  t.present += s.present;
  t.collected += s.collected;
  t.grasp_attempts += s.grasp_attempts;
  t.grasps_held += s.grasps_held;
  t.mis_sorted += s.mis_sorted;
  t.safety_stops += s.safety_stops;
  t.pedestrian_contacts += s.pedestrian_contacts;
  t.contacts_while_moving += s.contacts_while_moving;
  t.protective_stops += s.protective_stops;
  t.sim_seconds += s.sim_seconds;
  t.wall_seconds += s.wall_seconds;
  for (const auto& [cause, n] : s.failures) t.failures[cause] += n;
  t.collected_ratio = t.present ? static_cast<double>(t.collected) / t.present : 1.0;
  t.grasp_success_rate =
      t.grasp_attempts ? static_cast<double>(t.grasps_held) / t.grasp_attempts : 0.0;
  t.mean_seconds_per_item = t.collected ? t.sim_seconds / t.collected : 0.0;
}

PickEvalReport evaluate_pick(const vision::LitterCascadeModel& cascade,
                             const std::string& model_name, const PickEvalOptions& o,
                             const std::function<void(int, const PickSummary&)>& progress) {
  require_valid(o, "evaluate_pick");
  PickEvalReport report;
  report.model = model_name;
  report.first_seed = o.first_seed;
  for (int i = 0; i < o.scenes; ++i) {
    const PickSceneResult r = run_pick_scene(o.first_seed + i, cascade, o.pick);
    report.per_scene.push_back(r.summary);
    accumulate(report.summary, r.summary);
    if (progress) progress(i, r.summary);
  }
  return report;
}

nlohmann::json to_json(const PickSummary& s) {
  nlohmann::json failures = nlohmann::json::object();
  for (const char* cause :
       {"not_detected", "lost", "mis_measured", "grasp_missed", "out_of_reach", "timeout"})
    failures[cause] = s.failures.count(cause) ? s.failures.at(cause) : 0;
  return {{"scenes", s.scenes},
          {"present", s.present},
          {"collected", s.collected},
          {"collected_ratio", s.collected_ratio},
          {"grasp_attempts", s.grasp_attempts},
          {"grasp_success_rate", s.grasp_success_rate},
          {"mis_sorted", s.mis_sorted},
          {"safety_stops", s.safety_stops},
          {"pedestrian_contacts", s.pedestrian_contacts},
          {"contacts_while_moving", s.contacts_while_moving},
          {"protective_stops", s.protective_stops},
          {"mean_seconds_per_item", s.mean_seconds_per_item},
          {"sim_seconds", s.sim_seconds},
          {"wall_seconds", s.wall_seconds},
          {"posture_errors",
           {{"measured", s.measured},
            {"mean_position_m", s.mean_position_error_m},
            {"max_position_m", s.max_position_error_m},
            {"mean_yaw_deg", s.mean_yaw_error_deg},
            {"max_yaw_deg", s.max_yaw_error_deg}}},
          {"failures", failures}};
}

namespace {
nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json opt(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}
nlohmann::json deg(double rad) {
  return std::isfinite(rad) ? nlohmann::json(rad * kRadToDeg) : nlohmann::json();
}
}  // namespace

nlohmann::json to_json(const PickItem& it) {
  return {{"object", it.object},
          {"class", it.cls},
          {"kind", it.kind},
          {"steel", it.steel},
          {"standing", it.standing},
          {"true_centre", vec(it.true_centre)},
          {"true_yaw_deg", deg(it.true_yaw)},
          {"measured_centre", it.measured_centre ? vec(*it.measured_centre) : nlohmann::json()},
          {"measured_yaw_deg", it.measured_yaw ? deg(*it.measured_yaw) : nlohmann::json()},
          {"position_error_m", opt(it.position_error_m)},
          {"yaw_error_deg", opt(it.yaw_error_deg)},
          {"grasp_attempts", it.grasp_attempts},
          {"collected", it.collected},
          {"bin", it.bin ? nlohmann::json(robot::to_string(*it.bin)) : nlohmann::json()},
          {"mis_sorted", it.mis_sorted},
          {"failure", it.failure.empty() ? nlohmann::json() : nlohmann::json(it.failure)},
          {"started_s", it.started_s},
          {"ended_s", it.ended_s}};
}

nlohmann::json to_json(const pipeline::Event& e) {
  return {{"t_s", e.time_s},
          {"kind", pipeline::to_string(e.kind)},
          {"from", pipeline::to_string(e.from)},
          {"to", pipeline::to_string(e.to)},
          {"outcome", pipeline::to_string(e.outcome)},
          {"reason", e.reason},
          {"target", e.target}};
}

nlohmann::json to_json(const PickSceneResult& r) {
  nlohmann::json j = to_json(r.summary);
  j["seed"] = r.seed;
  j["time_limit_reached"] = r.run.time_limit;
  nlohmann::json items = nlohmann::json::array(), events = nlohmann::json::array(),
                 stages = nlohmann::json::object();
  for (const PickItem& it : r.items) items.push_back(to_json(it));
  for (const pipeline::Event& e : r.run.events) events.push_back(to_json(e));
  for (const auto& [state, t] : r.run.timing)
    stages[pipeline::to_string(state)] = {
        {"runs", t.runs},
        {"wall_s", t.wall_s},
        {"sim_s", t.sim_s},
        {"sensor_wall_s", t.sensor_wall_s},
        {"wall_per_sim", t.sim_s > 0 ? nlohmann::json(t.wall_s / t.sim_s) : nlohmann::json()}};
  nlohmann::json contacts = nlohmann::json::array();
  for (const sim::PedestrianContact& c : r.contacts)
    contacts.push_back({{"pedestrian", c.pedestrian},
                        {"t_s", c.time_s},
                        {"distance_m", c.distance_m},
                        {"robot_moving", c.robot_moving}});
  j["contacts"] = contacts;
  j["targets"] = items;
  j["stages"] = stages;
  j["frames"] = r.run.frames;
  j["events"] = events;
  return j;
}

nlohmann::json to_json(const PickEvalReport& r) {
  nlohmann::json j = to_json(r.summary);
  j["model"] = r.model;
  j["first_seed"] = r.first_seed;
  nlohmann::json per = nlohmann::json::array();
  for (const PickSummary& s : r.per_scene) per.push_back(to_json(s));
  j["per_scene"] = per;
  return j;
}

}  // namespace osr::eval
