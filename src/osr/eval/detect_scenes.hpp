#pragma once
// `osr eval detect --scenes N`: the eigenspace detector on simulated street scenes with their
// truth, split by lighting (the chapter's claim is robustness to light changes).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/sim/truth.hpp"
#include "osr/vision/detection_metrics.hpp"
#include "osr/vision/eigen_model.hpp"

namespace osr::eval {

struct SceneEvalOptions {
  int scenes = 20;  // street scenes, seeds first_seed … first_seed + scenes − 1
  std::uint64_t first_seed = 1;
  double threshold = 0.7;        // R_th of the headline figures
  double min_distance_m = 0.5;   // bottles to find lie 0.5 … 2 m from the robot (the chapter's
  double max_distance_m = 2.0;   // range); others are "don't care"
  int min_visible_pixels = 100;  // fewer visible pixels: "don't care" (occluded, tiny)
  double nms_iou = 0.3;          // the detector's NMS
  double min_ncc = 0.0;          // the detector's second test (DetectorOptions::min_ncc)
  std::string validate() const;
};

struct ThresholdCounts {
  double threshold = 0.0;  // R_th
  vision::MatchCounts counts;
};

struct LightingResult {
  std::string lighting;                // "all", "overcast" or "sunny"
  int scenes = 0;                      // scenes of this lighting
  std::optional<int> bottles_to_find;  // per lighting; unset for "all"
  vision::MatchCounts at_threshold;    // at the options' R_th
  std::vector<ThresholdCounts> sweep;  // every swept R_th, ascending
};

struct SceneDetectionReport {
  int scenes = 0;
  std::uint64_t first_seed = 0;
  std::string model;  // the model's name or how it was made
  int template_width = 0, template_height = 0, k = 0;
  double threshold = 0.0, min_ncc = 0.0, iou = 0.5;
  int bottles_to_find = 0;
  std::string to_find;                      // which bottles count, for a person
  vision::MatchCounts all;                  // all scenes at R_th: the headline precision and recall
  double mean_ms_per_frame = 0.0;           // the detector alone
  std::vector<LightingResult> by_lighting;  // "all", "overcast", "sunny"
};

// Renders the scenes (odd seeds sunny, even seeds overcast), detects in the left image, scores
// against the truth boxes at every swept threshold. Throws InvalidOptions on invalid options.
SceneDetectionReport evaluate_on_scenes(const vision::EigenModel& model,
                                        const std::string& model_name,
                                        const SceneEvalOptions& options);

// The left image (BGR and luminance) of street scene `seed` (odd seeds sunny, even overcast)
// with the head at its standard pose, as `osr sim scene` looks, and the scene's truth.
inline constexpr const char* kStreetSceneData =
    "simulated street scenes (odd seeds sunny, even overcast), left camera, head tilted 25°";
struct StreetCapture {
  cv::Mat bgr, gray;
  sim::SceneTruth truth;
  std::optional<PointGrid> scan;  // with_scan: the default tilt sweep after the stereo pair (Σr)
};
// How the street scenes look beyond what the seed draws: litter worn like the photos' and
// their rough grounds (sim::SceneOptions::worn_share, rough_ground). Default: the plain street.
struct StreetLook {
  double worn_share = 0.0;
  bool rough_ground = false;
  bool plain() const { return worn_share == 0 && !rough_ground; }
  // "" for the plain street, else e.g. "_worn0.7_rough" (cached scenes' names carry it).
  std::string tag() const;
  std::string validate() const;
};
StreetCapture capture_street_scene(std::uint64_t seed, const geometry::HeadGeometry& geo,
                                   bool with_scan = false, const StreetLook& look = {});

// The report's JSON (`osr eval detect --scenes N --json`).
nlohmann::json to_json(const SceneDetectionReport& report);

// precision, recall, true/false positives, false negatives and ignored, as JSON.
nlohmann::json counts_json(const vision::MatchCounts& counts);

}  // namespace osr::eval
