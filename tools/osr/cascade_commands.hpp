#pragma once
// The litter cascade's halves of osr train, osr detect and osr eval detect (issue 11): each
// parses nothing, calls one function and prints from its typed result.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "osr/eval/detect_cascade.hpp"
#include "osr/eval/detect_photos.hpp"
#include "osr/vision/litter_cascade.hpp"

namespace osr::tools {

struct CascadeTrainArgs {
  std::string out;
  int scenes = 200;
  std::uint64_t first_seed = 1;
  std::string cache;  // rendered scenes kept here
  eval::StreetLook look = eval::CascadeTrainingOptions{}.look;
  bool json = false;
  bool force = false;  // replace --out
  double lightness_contrast = vision::ProposalOptions{}.lightness_contrast;
  double colour_contrast = vision::ProposalOptions{}.colour_contrast;
  std::vector<int> ground_windows = vision::ProposalOptions{}.ground_windows;
  double stack_overlap = vision::ProposalOptions{}.stack_overlap;
  double texture_gain = vision::ProposalOptions{}.texture_gain;
  std::vector<int> copies = {3, 8, 6};  // lying, standing, can (CascadeTrainingOptions)
  double min_confidence = vision::CascadeOptions{}.min_confidence;
  double nms_cover = vision::CascadeOptions{}.nms_cover;
  int trees = vision::VerifierOptions{}.trees;
  int max_depth = vision::VerifierOptions{}.max_depth;
  bool chroma_hog = vision::VerifierOptions{}.chroma_hog;
  int crop_size = vision::VerifierOptions{}.crop_size;
  int work_width = vision::ProposalOptions{}.work_width;
  bool refine = eval::CascadeTrainingOptions{}.refine;  // also learn a box refiner
  double refine_from = vision::CascadeOptions{}.refine_from;
  double ridge = vision::BoxRefinerOptions{}.ridge;
  int refined_samples = eval::CascadeTrainingOptions{}.refined_samples_per_scene;
  std::string classifier = eval::CascadeTrainingOptions{}.verifier.classifier;
  double svm_c = vision::VerifierOptions{}.svm_c;
  double svm_gamma = vision::VerifierOptions{}.svm_gamma;
  int svm_max_background = vision::VerifierOptions{}.svm_max_background;
  double cnn_gate = vision::VerifierOptions{}.cnn_gate;
  double cnn_weight = vision::VerifierOptions{}.cnn_weight;
  int cnn_epochs = vision::VerifierOptions{}.cnn_epochs;
  int cnn_width = vision::VerifierOptions{}.cnn_width;
};
void run_train_cascade(const CascadeTrainArgs& a);

// `osr train --from-voc DIR` (the default method): the cascade trained on annotated photos.
// Unset options keep the photo defaults (eval::PhotoCascadeOptions).
struct PhotoTrainArgs {
  std::string out, voc_dir;
  int half = -1;  // -1 every photo, 0 the even-numbered, 1 the odd
  bool json = false;
  bool force = false;
  std::optional<double> lightness_contrast, colour_contrast, stack_overlap, min_confidence,
      nms_cover;
  std::optional<std::vector<int>> ground_windows;
  std::optional<int> trees, max_depth, variants, negatives, crop_size, max_detections, mined,
      mix_scenes, box_copies;
  eval::StreetLook mix_look;  // of the mixed-in scenes
  std::string cache;
  std::optional<double> context, relative_confidence;
  std::optional<bool> refine;
  std::optional<bool> chroma_hog;
  std::optional<std::string> classifier;
  std::optional<double> svm_c, svm_gamma;
  std::optional<int> svm_max_background;
  std::optional<double> cnn_gate, cnn_weight;
  std::optional<int> cnn_epochs, cnn_width;
};
void run_train_photo_cascade(const PhotoTrainArgs& a);

// `osr eval detect --voc DIR` with a cascade model, or without a model (the default method).
struct PhotoEvalArgs {
  std::string voc_dir, model;
  int half = -1;          // with a model: the photos scored (-1 all, 0 even, 1 odd)
  int train_half = 0;     // without: the half the cascade trains on
  std::string sim_model;  // a street cascade model for the sim→real gap ("": train one)
  int sim_scenes = 40;    // …on seeds 1 … this (0: no gap figure)
  std::string cache;
  bool eigenspace_too = true;
  bool json = false;
  // With a model: its detection settings overridden (to try them without retraining).
  std::optional<int> max_detections;
  std::optional<double> relative_confidence;
};
// The report; the caller prints it as the eigenspace photo report.
eval::PhotoDetectionReport photo_cascade_report(const PhotoEvalArgs& a);

struct CascadeDetectArgs {
  std::string model, image, out;
  std::string scan;  // a tilt scan (PCD, Σr) taken at the image's head angles: fuse with it
  bool json = false;
  bool force = false;  // replace --out
};
void run_detect_cascade(const CascadeDetectArgs& a);

struct CascadeEvalArgs {
  std::string model;  // "" = train one on seeds 1 … train_scenes
  int scenes = 50;
  std::uint64_t first_seed = 1000;
  int train_scenes = 200;
  std::string cache;
  eval::StreetLook look;  // of the scenes scored
  bool json = false;
  bool fuse = false;             // also score the cascade fused with a simulated tilt scan
  std::string draw;              // folder to write each scene's picture to (draw/litter_view.hpp)
  bool force = false;            // replace pictures in --draw
  vision::FusionOptions fusion;  // with fuse
  std::optional<double> refine_from;           // instead of the model's
  std::optional<double> texture_gain;          // the proposals', instead of the model's
  std::optional<double> cnn_gate, cnn_weight;  // an rtrees_cnn verifier's, instead of the model's
};
void run_eval_cascade(const CascadeEvalArgs& a);

}  // namespace osr::tools
