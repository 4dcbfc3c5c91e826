#include "osr/eval/detect_scenes.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "osr/core/error.hpp"
#include "osr/eval/simulator_templates.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/io/head_config.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/simulated_head.hpp"
#include "osr/sim/truth.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::eval {
namespace {

const std::vector<double> kSceneThresholds = {0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8};

cv::Rect2d to_rect(const sim::Box& b) { return {b[0], b[1], b[2], b[3]}; }

// A bottle the detector is asked to find: lying (the templates' pose), in the chapter's range,
// wholly inside the image and seen enough.
bool must_find(const sim::ObjectTruth& ob, cv::Size image, const SceneEvalOptions& o) {
  if (ob.cls != sim::LitterClass::kBottle || ob.standing || !ob.box_left) return false;
  const double d = std::hypot(ob.centre_robot.x(), ob.centre_robot.y());
  if (d < o.min_distance_m || d > o.max_distance_m) return false;
  const sim::Box& b = *ob.box_left;
  const bool inside =
      b[0] >= 1 && b[1] >= 1 && b[0] + b[2] <= image.width - 1 && b[1] + b[3] <= image.height - 1;
  return inside && ob.visible_pixels_left >= o.min_visible_pixels;
}

}  // namespace

nlohmann::json counts_json(const vision::MatchCounts& c) {
  return {{"precision", c.precision()},           {"recall", c.recall()},
          {"true_positives", c.true_positives},   {"false_positives", c.false_positives},
          {"false_negatives", c.false_negatives}, {"ignored", c.ignored}};
}

std::string SceneEvalOptions::validate() const {
  if (scenes < 1) return "scenes must be >= 1";
  if (!(threshold >= 0 && threshold <= 1)) return "threshold must lie in [0, 1]";
  if (!(min_distance_m >= 0 && max_distance_m > min_distance_m))
    return "need 0 <= min_distance_m < max_distance_m";
  if (min_visible_pixels < 0) return "min_visible_pixels must be >= 0";
  if (!(nms_iou > 0 && nms_iou <= 1)) return "nms_iou must lie in (0, 1]";
  if (!(min_ncc >= 0 && min_ncc <= 1)) return "min_ncc must lie in [0, 1]";
  return {};
}

std::string StreetLook::tag() const {
  if (plain()) return "";
  std::string t;
  if (worn_share > 0) t += "_worn" + short_number(worn_share);
  if (rough_ground) t += "_rough";
  return t;
}

std::string StreetLook::validate() const {
  if (!(worn_share >= 0 && worn_share <= 1)) return "worn_share must lie in [0, 1]";
  return {};
}

StreetCapture capture_street_scene(std::uint64_t seed, const geometry::HeadGeometry& geo,
                                   bool with_scan, const StreetLook& look) {
  require_valid(look, "capture_street_scene");
  sim::SceneOptions so;
  so.light = seed % 2 ? sim::Light::kSunny : sim::Light::kOvercast;
  so.worn_share = look.worn_share;
  so.rough_ground = look.rough_ground;
  sim::SimulatedHeadOptions ho;
  ho.seed = seed;
  sim::SimulatedHead head(sim::make_street_scene(seed, so), geo, {}, ho);
  head.move_to(geometry::kStandardHeadAngles);
  const head::StereoFrame frame = head.grab_stereo();
  StreetCapture c;
  c.truth = sim::compute_truth(head.scene(), geo, frame.angles, head.world_from_robot(),
                               head.last_render());
  c.bgr = frame.left;
  cv::cvtColor(frame.left, c.gray, cv::COLOR_BGR2GRAY);
  if (with_scan) c.scan = sim::simulate_tilt_scan(head, {}).grid;
  return c;
}

namespace {

// The truth boxes to find and the don't-care boxes (other litter, pedestrians).
std::pair<std::vector<cv::Rect2d>, std::vector<cv::Rect2d>> boxes_to_score(
    const sim::SceneTruth& truth, cv::Size image, const SceneEvalOptions& o) {
  std::vector<cv::Rect2d> wanted, dont_care;
  for (const auto& ob : truth.objects) {
    if (!ob.box_left) continue;
    (must_find(ob, image, o) ? wanted : dont_care).push_back(to_rect(*ob.box_left));
  }
  for (const auto& p : truth.pedestrians)
    if (p.box_left) dont_care.push_back(to_rect(*p.box_left));
  return {wanted, dont_care};
}

}  // namespace

SceneDetectionReport evaluate_on_scenes(const vision::EigenModel& model,
                                        const std::string& model_name, const SceneEvalOptions& o) {
  require_valid(o, "evaluate_on_scenes");
  const geometry::HeadGeometry geo = io::default_head_geometry();
  vision::DetectorOptions d;
  d.threshold = std::min(kSceneThresholds.front(), o.threshold);
  d.nms_iou = o.nms_iou;
  d.min_ncc = o.min_ncc;
  d.max_detections = 200;
  std::optional<vision::SubspaceDetector> detector;
  std::set<double> thresholds(kSceneThresholds.begin(), kSceneThresholds.end());
  thresholds.insert(o.threshold);
  // lighting → threshold → counts
  std::map<std::string, std::map<double, vision::MatchCounts>> at;
  std::map<std::string, int> scenes_per_light, bottles_per_light;
  double total_ms = 0;
  for (int s = 0; s < o.scenes; ++s) {
    const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(s);
    const StreetCapture capture = capture_street_scene(seed, geo);
    const cv::Mat& gray = capture.gray;
    const sim::SceneTruth& truth = capture.truth;
    if (!detector) detector.emplace(model, gray.size(), d);
    const auto t0 = std::chrono::steady_clock::now();
    const auto found = detector->detect(gray);
    total_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const auto [wanted, dont_care] = boxes_to_score(truth, gray.size(), o);
    const std::string light = truth.lighting;
    ++scenes_per_light[light];
    bottles_per_light[light] += static_cast<int>(wanted.size());
    for (double th : thresholds) {
      std::vector<vision::Detection> kept;
      for (const auto& f : found)
        if (f.score >= th) kept.push_back(f);
      const auto c = vision::match_detections(kept, wanted, 0.5, dont_care);
      at[light][th] += c;
      at["all"][th] += c;
    }
  }
  SceneDetectionReport r;
  r.scenes = o.scenes;
  r.first_seed = o.first_seed;
  r.model = model_name;
  r.template_width = model.width;
  r.template_height = model.height;
  r.k = model.k;
  r.threshold = o.threshold;
  r.min_ncc = o.min_ncc;
  r.to_find = "lying bottles " + short_number(o.min_distance_m) + "–" +
              short_number(o.max_distance_m) + " m away, wholly in the image, ≥ " +
              std::to_string(o.min_visible_pixels) +
              " visible pixels; cans, standing or cut bottles and pedestrians are don't-care";
  for (const auto& [light, per_th] : at) {
    LightingResult entry;
    entry.lighting = light;
    entry.at_threshold = per_th.at(o.threshold);
    entry.scenes = light == "all" ? o.scenes : scenes_per_light[light];
    if (light != "all") entry.bottles_to_find = bottles_per_light[light];
    for (const auto& [th, counts] : per_th) entry.sweep.push_back({th, counts});
    r.by_lighting.push_back(entry);
  }
  r.all = at["all"].at(o.threshold);
  for (const auto& [light, n] : bottles_per_light) r.bottles_to_find += n;
  r.mean_ms_per_frame = o.scenes ? total_ms / o.scenes : 0.0;
  return r;
}

nlohmann::json to_json(const SceneDetectionReport& r) {
  nlohmann::json by_light = nlohmann::json::object();
  for (const LightingResult& e : r.by_lighting) {
    nlohmann::json sweep = nlohmann::json::array();
    for (const ThresholdCounts& t : e.sweep) {
      nlohmann::json row = counts_json(t.counts);
      row["threshold"] = t.threshold;
      sweep.push_back(row);
    }
    nlohmann::json entry = counts_json(e.at_threshold);
    entry["scenes"] = e.scenes;
    if (e.bottles_to_find) entry["bottles_to_find"] = *e.bottles_to_find;
    entry["sweep"] = sweep;
    by_light[e.lighting] = entry;
  }
  return {{"what", "detect"},
          {"data", kStreetSceneData},
          {"scenes", r.scenes},
          {"first_seed", r.first_seed},
          {"model", r.model},
          {"template_size", {r.template_width, r.template_height}},
          {"k", r.k},
          {"threshold", r.threshold},
          {"min_ncc", r.min_ncc},
          {"iou", r.iou},
          {"bottles_to_find", r.bottles_to_find},
          {"to_find", r.to_find},
          {"precision", r.all.precision()},
          {"recall", r.all.recall()},
          {"mean_ms_per_frame", r.mean_ms_per_frame},
          {"by_lighting", by_light}};
}

}  // namespace osr::eval
