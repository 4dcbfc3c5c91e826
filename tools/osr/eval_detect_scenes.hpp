#pragma once
// `osr eval detect --scenes N`: the eigenspace detector on simulated street scenes with their
// truth, split by lighting (the chapter's claim is robustness to light changes).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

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

// Which of the simulator's templates a model is trained on.
struct SimulatorTemplates {
  bool sunny_too = false;                // the 432 lit overcast and also lit by the sun …
  std::vector<double> sun_azimuths_deg;  // … once per sun azimuth (empty: the scene's own sun)
  bool keep_ground = false;              // the floor and the cast shadow as background, not 0
};

// The osr commands that make those templates, for a person.
std::string describe(const SimulatorTemplates& set);

// The simulator's 432 chapter templates (grayscale) trained at width×height with K; the
// templates' object boxes come from the renderer's labels.
vision::EigenModel simulator_template_model(int width, int height, int k,
                                            const SimulatorTemplates& set = {});

// Renders the scenes (odd seeds sunny, even seeds overcast), detects in the left image, scores
// against the truth boxes; the JSON holds the figures per lighting and overall, with a
// threshold sweep.
nlohmann::json evaluate_on_scenes(const vision::EigenModel& model, const std::string& model_name,
                                  const SceneEvalOptions& options);

// A person's view of the JSON above.
void print_scene_evaluation(const nlohmann::json& result);

}  // namespace osr::tools
