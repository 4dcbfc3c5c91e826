#pragma once
// `osr eval detect --voc DIR`: precision and recall (IoU ≥ 0.5) of the eigenspace detector on
// annotated photos (Pascal-VOC). Without a model: the odd-numbered photos are scored, for a
// model trained on the simulator's templates and for one trained on crops of the
// even-numbered photos (two halves). With a given model there is nothing to train: every
// photo is scored.

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "osr/eval/photo_cascade.hpp"
#include "osr/eval/simulator_templates.hpp"
#include "osr/vision/detection_metrics.hpp"
#include "osr/vision/eigen_model.hpp"

namespace osr::eval {

struct PhotoEvalOptions {
  double threshold = 0.7;        // R_th of the headline figures
  double min_ncc = 0.0;          // the detector's second test (0: off)
  double upscale = 2.0;          // photos resized by this before searching
  int k = 20;                    // K of the models trained here
  SimulatorTemplates templates;  // which simulator templates the default model uses
  // The cascade (issue 11). A given model scores the photos of given_half (-1 all, 0 the
  // even-numbered, 1 the odd); without one, the default cascade trains on train_half and is
  // scored on the other, beside the eigenspace models unless eigenspace_too is false.
  int given_half = -1;
  int train_half = 0;
  PhotoCascadeOptions cascade;
  bool eigenspace_too = true;
  std::string validate() const;
};

struct ModelResult {
  std::string name;                          // given_model, simulator_templates or real_crops
  std::string trained_on;                    // for a person
  int templates = 0;                         // L
  std::map<double, vision::MatchCounts> at;  // threshold → counts
  double mean_ms = 0;                        // detector time per photo
  // Cascades: the model's confidence threshold (its headline; eigenspace models use the
  // report's R_th), the share of boxes a proposal covers at IoU ≥ 0.5, proposals per photo.
  std::optional<double> threshold, proposal_recall, mean_proposals;
  double train_s = 0;  // trained here: seconds
};

struct PhotoDetectionReport {
  std::string data;  // the folder
  // "all_photos" (a given model) or "odd_half" (trained on the even half here)
  std::string protocol;
  std::size_t photos_in_folder = 0;        // annotated photos read
  std::size_t test_photos = 0;             // scored photos
  std::size_t test_boxes = 0;              // their boxes
  std::vector<std::string> scored_photos;  // their file names, in the order scored
  double threshold = 0.7, upscale = 2.0, iou = 0.5;
  std::vector<ModelResult> models;  // the headline model last
};

// Reads the folder, trains what it needs and scores. `given`: the model to test, with its name;
// without it, the simulator-template model and the real-crops model. Throws io::InputError on
// an unreadable folder or photo, InvalidOptions on invalid options.
PhotoDetectionReport evaluate_on_photos(const std::string& voc_dir,
                                        const std::optional<vision::EigenModel>& given,
                                        const std::string& given_name,
                                        const PhotoEvalOptions& options);

// A given cascade model, on the photos of options.given_half.
PhotoDetectionReport evaluate_on_photos(const std::string& voc_dir,
                                        const vision::LitterCascadeModel& given,
                                        const std::string& given_name,
                                        const PhotoEvalOptions& options);

// The default protocol: the cascade trained here on one half (options.cascade), scored on the
// other; beside it the cascade whose verifier `sim` was trained on simulated street scenes
// alone, run with the photo proposals (the sim→real gap; none when null), and the eigenspace
// models. The headline model last.
PhotoDetectionReport evaluate_cascade_protocol(const std::string& voc_dir,
                                               const vision::LitterCascadeModel* sim,
                                               const std::string& sim_name,
                                               const PhotoEvalOptions& options);

nlohmann::json to_json(const PhotoDetectionReport& report);

}  // namespace osr::eval
