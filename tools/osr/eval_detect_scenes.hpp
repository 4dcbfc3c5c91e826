#pragma once
// `osr eval detect --scenes N`: the eigenspace detector on simulated street scenes with their
// truth, split by lighting (the chapter's claim is robustness to light changes).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "osr/vision/eigen_model.hpp"

namespace osr::tools {

struct SceneEvalOptions {
  int scenes = 20;  // street scenes, seeds first_seed … first_seed + scenes − 1
  std::uint64_t first_seed = 1;
  double threshold = 0.7;        // R_th of the headline figures
  double min_distance_m = 0.5;   // bottles to find lie 0.5 … 2 m from the robot (the chapter's
  double max_distance_m = 2.0;   // range); others are "don't care"
  int min_visible_pixels = 100;  // fewer visible pixels: "don't care" (occluded, tiny)
  double nms_iou = 0.3;          // the detector's NMS
  double min_ncc = 0.0;          // the detector's second test (DetectorOptions::min_ncc)
};

// The simulator's 432 chapter templates (grayscale, overcast; with sunny_too also the same 432
// lit by the sun) trained at width×height with K.
vision::EigenModel simulator_template_model(int width, int height, int k, bool sunny_too = false);

// Renders the scenes (odd seeds sunny, even seeds overcast), detects in the left image, scores
// against the truth boxes; the JSON holds the figures per lighting and overall, with a
// threshold sweep.
nlohmann::json evaluate_on_scenes(const vision::EigenModel& model, const std::string& model_name,
                                  const SceneEvalOptions& options);

// A person's view of the JSON above.
void print_scene_evaluation(const nlohmann::json& result);

}  // namespace osr::tools
