#include "eval_detect_scenes.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>
#include <vector>

#include "osr/io/config_error.hpp"
#include "osr/io/head_config.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/simulated_head.hpp"
#include "osr/sim/templates.hpp"
#include "osr/sim/truth.hpp"
#include "osr/vision/detection_metrics.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::tools {
namespace {

const std::vector<double> kSweep = {0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8};
constexpr double kDeg = M_PI / 180.0;

nlohmann::json counts_json(const vision::MatchCounts& c) {
  return {{"precision", c.precision()},           {"recall", c.recall()},
          {"true_positives", c.true_positives},   {"false_positives", c.false_positives},
          {"false_negatives", c.false_negatives}, {"ignored", c.ignored}};
}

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

// 0.5, not 0.500000.
std::string short_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

}  // namespace

std::string describe(const SimulatorTemplates& set) {
  std::string d = "osr sim templates --chapter-432";
  if (set.keep_ground) d += " --ground";
  if (set.sunny_too) {
    d += ", and the same with --sunny";
    if (!set.sun_azimuths_deg.empty()) {
      d += " --sun-azimuths ";
      for (size_t i = 0; i < set.sun_azimuths_deg.size(); ++i) {
        if (i) d += ',';
        d += short_number(set.sun_azimuths_deg[i]);
      }
    }
  }
  return d;
}

vision::EigenModel simulator_template_model(int width, int height, int k,
                                            const SimulatorTemplates& set) {
  sim::TemplateOptions so;
  so.chapter_subset = true;
  so.keep_ground = set.keep_ground;
  std::vector<cv::Mat> gray_templates;
  std::vector<cv::Rect2f> boxes;
  for (const bool sunny : {false, true}) {
    if (sunny && !set.sunny_too) continue;
    so.sunny = sunny;
    so.sun_azimuths_deg = sunny ? set.sun_azimuths_deg : std::vector<double>{};
    for (const auto& ti : sim::render_templates(so)) {
      cv::Mat gray;
      cv::cvtColor(ti.image, gray, cv::COLOR_BGR2GRAY);
      gray_templates.push_back(gray);
      boxes.emplace_back(ti.object_box);
    }
  }
  vision::TrainingOptions t;
  t.width = width;
  t.height = height;
  t.k = k;
  auto trained = vision::train_eigen_model(gray_templates, t, boxes);
  if (!trained.model) throw io::InputError("simulator templates", "", trained.error);
  return std::move(*trained.model);
}

nlohmann::json evaluate_on_scenes(const vision::EigenModel& model, const std::string& model_name,
                                  const SceneEvalOptions& o) {
  const geometry::HeadGeometry geo = io::default_head_geometry();
  const geometry::MotorAngles angles{0.0, 25.0 * kDeg, 0.0};  // as `osr sim scene` looks
  vision::DetectorOptions d;
  d.threshold = std::min(kSweep.front(), o.threshold);
  d.nms_iou = o.nms_iou;
  d.min_ncc = o.min_ncc;
  d.max_detections = 200;
  std::optional<vision::SubspaceDetector> detector;
  std::set<double> thresholds(kSweep.begin(), kSweep.end());
  thresholds.insert(o.threshold);
  // lighting → threshold → counts
  std::map<std::string, std::map<double, vision::MatchCounts>> at;
  std::map<std::string, int> scenes_per_light, bottles_per_light;
  double total_ms = 0;
  for (int s = 0; s < o.scenes; ++s) {
    const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(s);
    sim::SceneOptions so;
    so.light = static_cast<int>(seed % 2 ? sim::Light::kSunny : sim::Light::kOvercast);
    sim::SimulatedHeadOptions ho;
    ho.seed = seed;
    sim::SimulatedHead head(sim::make_street_scene(seed, so), geo, {}, ho);
    head.move_to(angles);
    const head::StereoFrame frame = head.grab_stereo();
    const sim::SceneTruth truth = sim::compute_truth(head.scene(), geo, frame.angles,
                                                     head.world_from_robot(), head.last_render());
    cv::Mat gray;
    cv::cvtColor(frame.left, gray, cv::COLOR_BGR2GRAY);
    if (!detector) detector.emplace(model, gray.size(), d);
    const auto t0 = std::chrono::steady_clock::now();
    const auto found = detector->detect(gray);
    total_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::vector<cv::Rect2d> wanted, dont_care;
    for (const auto& ob : truth.objects) {
      if (!ob.box_left) continue;
      (must_find(ob, gray.size(), o) ? wanted : dont_care).push_back(to_rect(*ob.box_left));
    }
    for (const auto& p : truth.pedestrians)
      if (p.box_left) dont_care.push_back(to_rect(*p.box_left));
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
  nlohmann::json by_light = nlohmann::json::object();
  for (const auto& [light, per_th] : at) {
    nlohmann::json sweep = nlohmann::json::array();
    for (const auto& [th, c] : per_th) {
      nlohmann::json row = counts_json(c);
      row["threshold"] = th;
      sweep.push_back(row);
    }
    nlohmann::json entry = counts_json(per_th.at(o.threshold));
    entry["scenes"] = light == "all" ? o.scenes : scenes_per_light[light];
    if (light != "all") entry["bottles_to_find"] = bottles_per_light[light];
    entry["sweep"] = sweep;
    by_light[light] = entry;
  }
  const vision::MatchCounts& all = at["all"].at(o.threshold);
  int bottles = 0;
  for (const auto& [light, n] : bottles_per_light) bottles += n;
  return {
      {"what", "detect"},
      {"data",
       "simulated street scenes (odd seeds sunny, even overcast), left camera, head "
       "tilted 25°"},
      {"scenes", o.scenes},
      {"first_seed", o.first_seed},
      {"model", model_name},
      {"template_size", {model.width, model.height}},
      {"k", model.k},
      {"threshold", o.threshold},
      {"min_ncc", o.min_ncc},
      {"iou", 0.5},
      {"bottles_to_find", bottles},
      {"to_find",
       "lying bottles " + short_number(o.min_distance_m) + "–" + short_number(o.max_distance_m) +
           " m away, wholly in the image, ≥ " + std::to_string(o.min_visible_pixels) +
           " visible pixels; cans, standing or cut bottles and pedestrians are don't-care"},
      {"precision", all.precision()},
      {"recall", all.recall()},
      {"mean_ms_per_frame", o.scenes ? total_ms / o.scenes : 0.0},
      {"by_lighting", by_light}};
}

void print_scene_evaluation(const nlohmann::json& r) {
  std::printf(
      "osr eval detect: %d simulated street scenes from seed %llu, model %s (%d×%d, K %d)\n",
      r["scenes"].get<int>(), r["first_seed"].get<unsigned long long>(),
      r["model"].get<std::string>().c_str(), r["template_size"][0].get<int>(),
      r["template_size"][1].get<int>(), r["k"].get<int>());
  std::printf("  to find: %s\n", r["to_find"].get<std::string>().c_str());
  std::printf("  IoU ≥ 0.5, %.0f ms per frame\n", r["mean_ms_per_frame"].get<double>());
  for (const auto& [light, e] : r["by_lighting"].items()) {
    std::printf("\n%s: %d scenes\n", light.c_str(), e["scenes"].get<int>());
    std::printf("  %6s %9s %7s %5s %5s %5s %7s\n", "R_th", "precision", "recall", "tp", "fp", "fn",
                "ignored");
    for (const auto& row : e["sweep"])
      std::printf("  %6.2f %9.3f %7.3f %5d %5d %5d %7d%s\n", row["threshold"].get<double>(),
                  row["precision"].get<double>(), row["recall"].get<double>(),
                  row["true_positives"].get<int>(), row["false_positives"].get<int>(),
                  row["false_negatives"].get<int>(), row["ignored"].get<int>(),
                  row["threshold"].get<double>() == r["threshold"].get<double>() ? "  ← R_th" : "");
  }
  std::printf("\nprecision %.3f recall %.3f (R_th %.2f, all scenes)\n",
              r["precision"].get<double>(), r["recall"].get<double>(),
              r["threshold"].get<double>());
}

}  // namespace osr::tools
