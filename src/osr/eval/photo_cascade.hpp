#pragma once
// The litter cascade on real annotated photos (issue 11; `osr train --from-voc`, `osr eval
// detect --voc` with a cascade model): the verifier trained on the photos' boxes, augmented
// (the eight flips and quarter turns of each photo, colour and brightness jitter, jittered
// boxes), with the proposals that miss every box as hard negatives; and the cascade scored on
// photos at a sweep of confidence thresholds.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "osr/eval/detect_scenes.hpp"
#include "osr/io/voc_annotation.hpp"
#include "osr/vision/detection_metrics.hpp"
#include "osr/vision/litter_cascade.hpp"

namespace osr::eval {

// The cascade options of a photo model: every size relative to a frame 320 px wide, ground
// windows large enough for bottles that fill half the photo, no cap on a box's size.
vision::CascadeOptions photo_cascade_options();
// The verifier of a photo model: a finer HOG crop (48²) than the street's 32².
vision::VerifierOptions photo_verifier_options();

struct PhotoCascadeOptions {
  vision::CascadeOptions cascade = photo_cascade_options();
  vision::VerifierOptions verifier = photo_verifier_options();
  int variants = 8;              // augmented copies of each photo (1 … 8: the dihedral group)
  int box_copies = 3;            // jittered copies of each box per copy of the photo (and itself)
  double box_jitter = 0.08;      // shift and scale of a jittered box, share of its size
  double colour_jitter = 0.2;    // brightness gain ±this, channel gains ±this / 2
  int negatives_per_photo = 40;  // proposals with IoU < 0.4 to every box, per photo copy
  // Then a second forest, with the misses the first one scores highest added as negatives
  // (at most this many per photo copy; 0 = one forest).
  int mined_per_photo = 10;
  // A box refiner (vision/box_refiner.hpp) learnt from the proposals overlapping a box by
  // refine_min_iou or more and from boxes moved at random; the second forest then also learns
  // from up to refined_per_photo refined boxes per photo copy. Off: on the photos it cost
  // P 0.745 → 0.642 and R 0.530 → 0.515 (docs/vision.md), where the street gains.
  bool refine = false;
  vision::BoxRefinerOptions refiner;
  double refine_min_iou = 0.25;
  int refined_per_photo = 10;
  // Simulated street scenes mixed in (seeds sim_first_seed …, at the frame width): their
  // litter boxes as positives, their proposals that miss all litter as negatives (0 = none).
  int sim_scenes = 0;
  std::uint64_t sim_first_seed = 1;
  std::string sim_cache_dir;
  StreetLook sim_look;
  std::uint64_t seed = 1;
  std::string validate() const;
};

struct PhotoCascadeTraining {
  vision::LitterCascadeModel model;
  std::map<std::string, int> samples;  // per label name
  double train_s = 0;                  // features and forest, wall
};

// Trains on every box of the given photos (each a bottle: label bottle_lying). Throws
// InvalidOptions on bad options, io::InputError on an unreadable photo or no boxes.
PhotoCascadeTraining train_cascade_on_photos(const std::vector<io::VocAnnotation>& photos,
                                             const PhotoCascadeOptions& options);

// One cascade scored on photos: counts at each confidence threshold (the model's among them),
// and the share of boxes some proposal covers at IoU ≥ 0.5.
struct PhotoCascadeScore {
  std::map<double, vision::MatchCounts> at;
  double proposal_recall = 0;
  double mean_proposals = 0;
  double mean_ms = 0;  // proposals + verifier per photo
};

PhotoCascadeScore score_cascade_on_photos(const vision::LitterVerifier& verifier,
                                          const vision::CascadeOptions& options,
                                          const std::vector<io::VocAnnotation>& photos,
                                          const vision::BoxRefiner* refiner = nullptr);

// The flips and quarter turns of an image: variant v in 0 … 7 (0 = as it is), and where a box
// goes under it.
cv::Mat dihedral_image(const cv::Mat& image, int variant);
cv::Rect dihedral_box(const cv::Rect& box, cv::Size image, int variant);

}  // namespace osr::eval
