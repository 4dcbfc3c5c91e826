#include "osr/eval/scan_eval.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

#include "osr/core/error.hpp"
#include "osr/sim/litter_catalog.hpp"
#include "osr/sim/simulated_head.hpp"
#include "osr/synthetic/synthetic_scene.hpp"

namespace osr::eval {

namespace {

constexpr double kBandSplit = 1.25;  // m: the near and far distance bands meet here

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

std::optional<double> finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

// a / b, unset when b is 0.
std::optional<double> ratio(std::size_t a, std::size_t b) {
  return b ? std::optional<double>(static_cast<double>(a) / static_cast<double>(b)) : std::nullopt;
}

nlohmann::json number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// The figures of one group of scored objects.
struct Group {
  std::size_t objects = 0, detected = 0, pose_ok = 0;
  std::vector<double> centre_mm, axis_deg, yaw_deg;

  void add(const eval::BottleScore& b) {
    ++objects;
    if (!b.detected) return;
    ++detected;
    pose_ok += b.pose_correct;
    centre_mm.push_back(b.center_error * 1000);
    axis_deg.push_back(b.axis_error_deg);
    if (!b.truly_standing && b.pose_correct) yaw_deg.push_back(b.yaw_error_deg);
  }
  GroupFigures figures() const {
    GroupFigures g;
    g.objects = objects;
    g.detected = detected;
    g.pose_ok = pose_ok;
    g.detection_rate = ratio(detected, objects);
    g.pose_accuracy = ratio(pose_ok, detected);
    g.center_error_mm_median = finite(median(centre_mm));
    g.center_error_mm_p90 = finite(quantile(centre_mm, 0.9));
    g.axis_error_deg_median = finite(median(axis_deg));
    g.axis_error_deg_p90 = finite(quantile(axis_deg, 0.9));
    g.yaw_error_deg_median = finite(median(yaw_deg));
    g.yaw_error_deg_p90 = finite(quantile(yaw_deg, 0.9));
    return g;
  }
};

nlohmann::json group_json(const GroupFigures& g) {
  return {{"objects", g.objects},
          {"detected", g.detected},
          {"detection_rate", number(g.detection_rate)},
          {"pose_accuracy", number(g.pose_accuracy)},
          {"center_error_mm_median", number(g.center_error_mm_median)},
          {"center_error_mm_p90", number(g.center_error_mm_p90)},
          {"axis_error_deg_median", number(g.axis_error_deg_median)},
          {"axis_error_deg_p90", number(g.axis_error_deg_p90)},
          {"yaw_error_deg_median", number(g.yaw_error_deg_median)},
          {"yaw_error_deg_p90", number(g.yaw_error_deg_p90)}};
}

}  // namespace

std::string ScanEvalOptions::validate() const {
  if (scenes < 1) return "scenes must be >= 1";
  if (auto why = sweep.validate(); !why.empty()) return "sweep: " + why;
  if (!(score.match_distance > 0)) return "score.match_distance must be > 0";
  if (!(score.min_distance >= 0 && score.max_distance > score.min_distance))
    return "need 0 <= score.min_distance < score.max_distance";
  return {};
}

eval::ScanTruth scan_truth(const sim::Scene& scene, const geometry::Transform& world_from_robot) {
  eval::ScanTruth t;
  const geometry::Transform robot_from_world = world_from_robot.inverse();
  t.floor_normal = world_from_robot.linear().transpose() * Eigen::Vector3d::UnitZ();
  t.floor_offset = -Eigen::Vector3d::UnitZ().dot(world_from_robot.translation());
  for (std::size_t k = 0; k < scene.litter.size(); ++k) {
    const sim::LitterObject& ob = scene.litter[k];
    const sim::LitterKind& kind = sim::litter_catalog()[static_cast<std::size_t>(ob.kind)];
    eval::TrueObject o;
    o.center = robot_from_world * ob.centre_world();
    o.axis = (robot_from_world.linear() * ob.axis_world).normalized();
    o.radius = kind.radius;
    o.length = kind.length;
    o.standing = ob.standing;
    o.label = kLabelObjectBase + static_cast<std::uint32_t>(k);
    o.cls = kind.cls;
    t.objects.push_back(o);
  }
  return t;
}

SimulatedScanCase simulated_scan_case(std::uint64_t seed, const geometry::HeadGeometry& head,
                                      const head::TiltSweep& sweep) {
  sim::SimulatedHeadOptions ho;
  ho.seed = seed;
  sim::SimulatedHead sim_head(sim::make_street_scene(seed), head, {}, ho);
  if (!sim_head.move_to(kImageAngles))
    throw InvalidOptions("simulated_scan_case: the image angles lie beyond the head's limits");
  sim_head.grab_stereo();
  SimulatedScanCase c;
  c.grid = sim::simulate_tilt_scan(sim_head, sweep).grid;
  c.truth = scan_truth(sim_head.scene(), sim_head.world_from_robot());
  c.viewpoint = head.kinematics.pivot_in_robot;
  return c;
}

namespace {

// A scene of synthetic::random_scene rendered by the geometric URG model, with its truth.
SimulatedScanCase synthetic_scan_case(std::mt19937_64& scene_rng, std::mt19937_64& noise_rng) {
  const synthetic::SyntheticScanOptions scan;
  const synthetic::SyntheticScene scene = synthetic::random_scene({}, scene_rng);
  SimulatedScanCase c;
  c.grid = synthetic::render_synthetic_scan(scene, scan, noise_rng);
  c.truth = eval::scan_truth(scene);
  c.viewpoint = scan.kinematics.pivot_in_robot;
  return c;
}

// The report's entry of object `index` of scene `seed`, in mm and degrees.
ScoredObject scored_object(std::uint64_t seed, std::size_t index, const eval::BottleScore& b) {
  ScoredObject so;
  so.seed = seed;
  so.object = index;
  so.cls = b.cls;
  so.standing = b.truly_standing;
  so.distance = b.distance;
  so.points = b.points;
  so.detected = b.detected;
  so.pose_correct = b.pose_correct;
  so.center_error_mm = b.center_error * 1000;
  so.center_offset_mm = {b.center_offset.x() * 1000, b.center_offset.y() * 1000,
                         b.center_offset.z() * 1000};
  so.axis_error_deg = b.axis_error_deg;
  so.yaw_error_deg = b.yaw_error_deg;
  return so;
}

}  // namespace

namespace {

// The sums over the scenes, scene by scene.
struct Tally {
  std::size_t tp = 0, inliers = 0, floor_truth = 0, extra = 0, out_of_range = 0, too_few = 0;
  int floors_found = 0;
  std::vector<double> angle, ms;
  Group all, near, far;
  std::map<std::string, Group> by_class;
  std::vector<ScoredObject> per_object;

  void add(std::uint64_t seed, const eval::SceneScore& sc, const eval::ScoreOptions& score,
           bool list_objects) {
    tp += sc.floor_true_positive;
    inliers += sc.floor_inliers;
    floor_truth += sc.floor_truth;
    floors_found += sc.floor_found;
    if (sc.floor_found) angle.push_back(sc.floor_angle_error_deg);
    extra += sc.unmatched_objects;
    for (const eval::BottleScore& b : sc.bottles) {
      if (!b.scored) {
        const bool in_range = b.distance >= score.min_distance && b.distance <= score.max_distance;
        (in_range ? too_few : out_of_range)++;
        continue;
      }
      all.add(b);
      if (list_objects)
        per_object.push_back(
            scored_object(seed, static_cast<std::size_t>(&b - sc.bottles.data()), b));
      by_class[sim::to_string(b.cls)].add(b);
      (b.distance < kBandSplit ? near : far).add(b);
    }
  }
};

// The report of the tally: figures, the scoring rule and the distance bands in words.
ScanEvalReport report_of(Tally& t, const ScanEvalOptions& o, const eval::ScoreOptions& score) {
  const bool sim = o.source == ScanSource::kSimulator;
  char near_name[64], far_name[64], rule[256];
  std::snprintf(near_name, sizeof near_name, "%.2g-%.3gm", score.min_distance, kBandSplit);
  std::snprintf(far_name, sizeof far_name, "%.3g-%.2gm", kBandSplit, score.max_distance);
  std::snprintf(rule, sizeof rule,
                "objects %.2g-%.2g m from the robot (horizontal) with >= %d points in the scan",
                score.min_distance, score.max_distance, score.min_points);
  ScanEvalReport r;
  r.source = o.source;
  r.method = o.method;
  r.scenes = o.scenes;
  r.first_seed = o.first_seed;
  r.data = sim ? "simulated street scenes (sim::make_street_scene, seeds first_seed…), the "
                 "simulated head's URG-04LX tilt sweep"
               : "synthetic URG-04LX tilt scans (synthetic::random_scene, geometric URG model)";
  r.should_detect = sim ? std::string(rule) : std::string("every cylinder of the scene");
  r.floor_found = t.floors_found;
  r.floor_precision = ratio(t.tp, t.inliers);
  r.floor_recall = ratio(t.tp, t.floor_truth);
  r.plane_angle_error_deg = finite(median(t.angle));
  r.all = t.all.figures();
  r.unmatched_objects = t.extra;
  if (sim) {
    r.not_scored_out_of_range = t.out_of_range;
    r.not_scored_too_few_points = t.too_few;
  }
  for (const auto& [cls, g] : t.by_class) r.by_class.emplace_back(cls, g.figures());
  r.by_distance = {{near_name, t.near.figures()}, {far_name, t.far.figures()}};
  r.ms_median = finite(median(t.ms));
  if (o.list_objects) r.per_object = std::move(t.per_object);
  return r;
}

}  // namespace

ScanEvalReport evaluate_scans(const ScanEvalOptions& o, const geometry::HeadGeometry& head) {
  require_valid(o, "evaluate_scans");
  const bool sim = o.source == ScanSource::kSimulator;
  cloud::ScanMeasurementOptions measure;
  measure.method = o.method;
  eval::ScoreOptions score = o.score;
  if (!sim) {  // every object of the synthetic scenes is scored (they lie at 0.5–2 m)
    score.min_distance = 0.0;
    score.max_distance = 1e9;
    score.min_points = 0;
  }
  std::mt19937_64 scene_rng(o.first_seed), noise_rng(o.first_seed ^ 0x9E3779B97F4A7C15ull);
  Tally tally;
  for (int s = 0; s < o.scenes; ++s) {
    const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(s);
    const SimulatedScanCase c =
        sim ? simulated_scan_case(seed, head, o.sweep) : synthetic_scan_case(scene_rng, noise_rng);
    measure.psf.viewpoint = measure.rht.viewpoint = c.viewpoint;
    measure.seed = seed;
    const auto t0 = std::chrono::steady_clock::now();
    const cloud::ScanMeasurement m = cloud::measure_scan(c.grid, measure);
    tally.ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    tally.add(seed, eval::score_scan(c.truth, c.grid, m, score), score, o.list_objects);
  }
  return report_of(tally, o, score);
}

nlohmann::json to_json(const ScanEvalReport& r) {
  const bool sim = r.source == ScanSource::kSimulator;
  nlohmann::json out = {
      {"what", "scan"},
      {"source", sim ? "sim" : "synthetic"},
      {"method", r.method == cloud::PlaneMethod::kRht ? "rht" : "psf"},
      {"scenes", r.scenes},
      {"first_seed", r.first_seed},
      {"data", r.data},
      {"should_detect", r.should_detect},
      {"floor_found", r.floor_found},
      {"floor_precision", number(r.floor_precision)},
      {"floor_recall", number(r.floor_recall)},
      {"plane_angle_error_deg", number(r.plane_angle_error_deg)},
  };
  const nlohmann::json overall = group_json(r.all);
  for (auto it = overall.begin(); it != overall.end(); ++it) out[it.key()] = it.value();
  out["unmatched_objects"] = r.unmatched_objects;
  if (r.not_scored_out_of_range) out["not_scored_out_of_range"] = *r.not_scored_out_of_range;
  if (r.not_scored_too_few_points) out["not_scored_too_few_points"] = *r.not_scored_too_few_points;
  nlohmann::json classes = nlohmann::json::object();
  for (const auto& [cls, g] : r.by_class) classes[cls] = group_json(g);
  out["by_class"] = classes;
  nlohmann::json bands = nlohmann::json::object();
  for (const auto& [band, g] : r.by_distance) bands[band] = group_json(g);
  out["by_distance"] = bands;
  out["ms_median"] = number(r.ms_median);
  if (r.per_object) {
    nlohmann::json list = nlohmann::json::array();
    for (const ScoredObject& b : *r.per_object) {
      list.push_back({{"seed", b.seed},
                      {"object", b.object},
                      {"class", sim::to_string(b.cls)},
                      {"standing", b.standing},
                      {"distance", b.distance},
                      {"points", b.points},
                      {"detected", b.detected},
                      {"pose_correct", b.pose_correct},
                      {"center_error_mm", b.center_error_mm},
                      {"center_offset_mm",
                       {b.center_offset_mm.x(), b.center_offset_mm.y(), b.center_offset_mm.z()}},
                      {"axis_error_deg", b.axis_error_deg},
                      {"yaw_error_deg", b.yaw_error_deg}});
    }
    out["per_object"] = list;
  }
  out["goals"] = {{"center_error_mm_median", r.goal_center_error_mm},
                  {"axis_error_deg_median", r.goal_axis_error_deg}};
  return out;
}

}  // namespace osr::eval
