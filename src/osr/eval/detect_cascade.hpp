#pragma once
// The litter cascade (issue 11) on simulated street scenes: rendering and caching labelled
// scenes, training the verifier on them (positives from the truth boxes and the proposals that
// hit them, hard negatives from every other proposal), and scoring the cascade per class, per
// light and per distance band (`osr train --method cascade`, `osr eval detect --method cascade`).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"
#include "osr/eval/detect_scenes.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/vision/detection_metrics.hpp"
#include "osr/vision/litter_cascade.hpp"
#include "osr/vision/lrf_fusion.hpp"

namespace osr::eval {

struct LitterTruth {
  cv::Rect2d box;  // box_left of the truth: the projection of the whole object
  vision::LitterKind kind = vision::LitterKind::kBottleLying;
  double distance_m = 0;                                   // from the robot's origin, on the ground
  Eigen::Vector3d centre_robot = Eigen::Vector3d::Zero();  // Σr, m
  int visible_pixels = 0;
  bool inside = false;  // wholly inside the image
};

struct LabelledScene {
  std::uint64_t seed = 0;
  std::string light;  // "sunny" or "overcast"
  cv::Mat bgr;        // the left image
  std::vector<LitterTruth> litter;
  std::vector<cv::Rect2d> pedestrians;
};

// The labelled scene of a capture of street scene `seed` (detect_scenes.hpp).
LabelledScene labelled_scene(std::uint64_t seed, const StreetCapture& capture);

// Street scene `seed` as `osr eval detect --scenes` renders it; with a cache folder, read from
// it when it holds the scene (street_<seed>.png and .json) and written to it otherwise.
// `look` other than plain: the street worn and rough like the photos (StreetLook).
LabelledScene labelled_street_scene(std::uint64_t seed, const std::string& cache_dir = "",
                                    const StreetLook& look = {});

// The street verifier: the forest and, on the boxes it finds likely, a small CNN (tuning seeds
// 500–539: P / R 0.912 / 0.882 with the forest alone; docs/vision.md "A CNN beside the forest").
inline vision::VerifierOptions street_verifier_options() {
  vision::VerifierOptions v;
  v.classifier = "rtrees_cnn";
  return v;
}

struct CascadeTrainingOptions {
  int scenes = 200;  // training scenes, seeds first_seed … (keep below 1000: tuning seeds)
  std::uint64_t first_seed = 1;
  std::string cache_dir;  // rendered scenes kept here ("" = none)
  // The plain street: trained with half its litter worn (--worn 0.5) the verifier gains recall
  // on worn litter and on the real photos but loses on the plain street, by which the issue's
  // goals are measured (tuning seeds: P / R 0.912 / 0.882 → 0.898 / 0.868; docs/vision.md).
  StreetLook look;
  vision::VerifierOptions verifier = street_verifier_options();
  vision::CascadeOptions cascade;
  int negatives_per_scene = 80;  // hard negatives kept per scene (random among the proposals)
  // Samples per truth box, by kind (background, lying, standing, can): the box and jittered
  // copies. The street holds fewer standing bottles and cans than lying bottles, and the
  // forest votes by counts, so the rarer kinds get more copies.
  std::array<int, vision::kLitterLabels> copies_per_kind = {0, 3, 8, 6};
  double max_distance_m = 4.5;  // litter farther away is not a positive
  // Also learn a box refiner (vision/box_refiner.hpp) from every proposal that overlaps a
  // positive's truth box by refine_min_iou or more, and from truth boxes moved at random.
  bool refine = true;
  vision::BoxRefinerOptions refiner;
  double refine_min_iou = 0.25;
  // Then a second forest that also learns from up to this many refined boxes per scene (0 =
  // one forest).
  int refined_samples_per_scene = 40;
  std::string validate() const;
};

// Training samples of a box refiner: feature rows of boxes and the true boxes they should become.
struct RefinerSamples {
  cv::Mat rows;
  std::vector<cv::Rect2d> boxes, truths;
  void add(const cv::Mat& row, const cv::Rect& box, const cv::Rect2d& truth);
};

// A truth box for labelling training boxes: `kind` when a box on it may be a positive, nullopt
// when it may not (too far, cut by the frame), though a box on it is no background either.
struct TrainingTruth {
  cv::Rect2d box;
  std::optional<vision::LitterKind> kind;
};

// The boxes the refiner moved among `scored` (score_boxes appends them after the proposals),
// labelled for a second forest: on a positive truth at IoU ≥ 0.6, its kind; at IoU < 0.4 with
// every truth and given any litter vote, background; at most `max` of them, drawn at random.
std::vector<std::pair<cv::Rect, vision::LitterKind>> refined_training_boxes(
    const std::vector<vision::ScoredBox>& scored, const std::vector<TrainingTruth>& truths, int max,
    std::mt19937_64& rng);

struct CascadeTrainingReport {
  vision::LitterCascadeModel model;
  std::map<std::string, int> samples;  // per label name, and "refiner" for the box refiner
  double render_s = 0, train_s = 0;
};

CascadeTrainingReport train_cascade_on_scenes(const CascadeTrainingOptions& options);

struct CascadeEvalOptions {
  int scenes = 50;
  std::uint64_t first_seed = 1000;
  std::string cache_dir;
  StreetLook look;               // the plain street, or worn litter and rough grounds
  int min_visible_pixels = 100;  // fewer: don't care
  // Also run a tilt scan per scene (rendered afresh, not cached) and score the fused cascade
  // (vision/lrf_fusion.hpp) inside the LRF's reach.
  bool fuse = false;
  vision::FusionOptions fusion;
  // Called with each scene, its scored proposals and the camera's detections (to draw them).
  std::function<void(const LabelledScene&, const std::vector<vision::ScoredBox>&,
                     const std::vector<vision::LitterDetection>&)>
      on_scene;
  std::string validate() const;
};

// Precision and recall of one slice of the truth (a class, a light, a distance band).
struct CascadeSlice {
  vision::MatchCounts counts;
  int to_find = 0;
  double proposal_recall = 0;  // share of the slice's objects some proposal covers at IoU ≥ 0.5
  // Where each object to find went: "found"; lost because no proposal covers it ("no_proposal",
  // or "proposal_loose" when the best proposal reaches IoU 0.3 … 0.5), because the verifier
  // scores every covering proposal below the threshold ("verifier_rejects"), because the ones
  // above it carry another kind ("wrong_kind", per class), or to NMS ("suppressed").
  std::map<std::string, int> fate;
};

struct CascadeSceneReport {
  int scenes = 0;
  std::uint64_t first_seed = 0;
  StreetLook look;
  std::string model;
  double min_confidence = 0;
  std::string to_find;
  CascadeSlice headline;                        // every class, 0.5–2 m, wholly in view
  std::map<double, vision::MatchCounts> sweep;  // headline at other confidence thresholds
  std::map<std::string, CascadeSlice> by_class, by_light, by_distance;
  double mean_ms_per_frame = 0, mean_proposals = 0;
  // With fuse: 0.5–2 m litter inside the LRF's reach, camera only and fused, and the error of
  // the fused detections' 3-D centres (those matched to the truth and confirmed by a body).
  std::optional<CascadeSlice> camera_in_reach, fused_in_reach;
  std::map<std::string, CascadeSlice> camera_in_reach_by_class, fused_in_reach_by_class;
  std::vector<double> centre_errors_mm;  // sorted
  std::optional<double> centre_error_mm_median, centre_error_mm_p90;
  int centres_within_30_mm = 0;
};

// Scores one scene's detections against its objects to find that `wanted` accepts: every class
// together into `total`, and each class alone (its detections against its objects, the other
// classes don't care) into by_class. The classes' to_find sum to the total's; so do tp, fp and
// fn while every detection carries its object's kind (one of the wrong kind finds its object in
// the total only).
void score_split_by_class(CascadeSlice& total, std::map<std::string, CascadeSlice>& by_class,
                          const LabelledScene& scene,
                          const std::vector<vision::LitterDetection>& detections,
                          const std::vector<vision::ScoredBox>& scored, double min_confidence,
                          const CascadeEvalOptions& options,
                          const std::function<bool(const LitterTruth&)>& wanted);

CascadeSceneReport evaluate_cascade_on_scenes(const vision::LitterCascadeModel& model,
                                              const std::string& model_name,
                                              const CascadeEvalOptions& options);

nlohmann::json to_json(const CascadeSceneReport& report);

// The bodies a tilt scan (Σr) measures: cloud::measure_scan with the scan evaluation's
// settings, the viewpoint at the head's tilt pivot.
std::vector<vision::LrfBody> measured_bodies(const PointGrid& scan,
                                             const geometry::HeadGeometry& geo,
                                             std::uint64_t seed = 1);

}  // namespace osr::eval
