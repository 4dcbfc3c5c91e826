#pragma once
// The litter cascade's halves of osr train, osr detect and osr eval detect (issue 11): each
// parses nothing, calls one function and prints from its typed result.

#include <cstdint>
#include <string>
#include <vector>

#include "osr/eval/detect_cascade.hpp"
#include "osr/vision/litter_cascade.hpp"

namespace osr::tools {

struct CascadeTrainArgs {
  std::string out;
  int scenes = 200;
  std::uint64_t first_seed = 1;
  std::string cache;  // rendered scenes kept here
  bool json = false;
  bool force = false;  // replace --out
  double lightness_contrast = vision::ProposalOptions{}.lightness_contrast;
  double colour_contrast = vision::ProposalOptions{}.colour_contrast;
  std::vector<int> ground_windows = vision::ProposalOptions{}.ground_windows;
  double stack_overlap = vision::ProposalOptions{}.stack_overlap;
  std::vector<int> copies = {3, 8, 6};  // lying, standing, can (CascadeTrainingOptions)
  double min_confidence = vision::CascadeOptions{}.min_confidence;
  double nms_cover = vision::CascadeOptions{}.nms_cover;
  int trees = vision::VerifierOptions{}.trees;
  int max_depth = vision::VerifierOptions{}.max_depth;
  bool chroma_hog = vision::VerifierOptions{}.chroma_hog;
  int crop_size = vision::VerifierOptions{}.crop_size;
  int work_width = vision::ProposalOptions{}.work_width;
};
void run_train_cascade(const CascadeTrainArgs& a);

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
  bool json = false;
  bool fuse = false;   // also score the cascade fused with a simulated tilt scan
  std::string draw;    // folder to write each scene's picture to (draw/litter_view.hpp)
  bool force = false;  // replace pictures in --draw
};
void run_eval_cascade(const CascadeEvalArgs& a);

}  // namespace osr::tools
