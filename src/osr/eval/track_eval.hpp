#pragma once
// `osr eval track`: the detect → track loop beside OpenCV's CSRT and KCF, on simulated driving
// sequences (the robot driving toward the nearest litter while pedestrians cross, truth boxes
// per frame) and on a real sequence in OTB's layout, all from the same first box.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "osr/eval/peer_trackers.hpp"
#include "osr/eval/track_scoring.hpp"
#include "osr/vision/track_loop.hpp"

namespace osr::eval {

struct TrackEvalOptions {
  int sequences = 10;               // simulated sequences, seeds first_seed …
  std::uint64_t first_seed = 1000;  // held-out seeds from 1000 (tune below)
  int frames = 60;                  // frames per sequence (0.1 s apart)
  int min_visible_pixels = 150;     // the target counts as visible from this many seen pixels
  double min_iou = 0.5;             // success threshold
  // The loop's detector on the simulated sequences: the eigenspace detector trained on the
  // simulator's chapter templates (osr eval detect's default model), or none (colour only).
  bool detector = true;
  int template_width = 90, template_height = 66, k = 20;
  bool peers = true;  // also run CSRT and KCF
  vision::TrackLoopOptions loop;
  std::string validate() const;
};

// How the loop did per kind of target: clear PET carries hue only on its label, cap and neck
// ring, so the share of the first box's pixels that carry hue says what the histogram had.
struct KindFigures {
  std::string kind;         // litter_catalog() name
  int sequences = 0;        // sequences with this target
  double hue_fraction = 0;  // mean share of the first box's pixels carrying hue
  double success_rate = 0;  // the loop's, over the visible frames of those sequences
};

struct TrackEvalReport {
  std::string data;  // what was tracked, for a person
  int sequences = 0;
  std::uint64_t first_seed = 0;
  int frames = 0;
  std::string loop_detector;           // which detector the loop ran
  std::vector<TrackFigures> trackers;  // the loop first, then the peers
  std::vector<KindFigures> by_kind;    // simulated sequences only
};

// Renders the sequences (street scenes of those seeds) and scores the loop and the peers.
// Throws InvalidOptions on invalid options.
TrackEvalReport evaluate_tracking_on_simulation(const TrackEvalOptions& options);

// Scores the loop (colour only, or with `detector` when given) and the peers on an OTB
// sequence from its first truth box (every frame with a truth box counts as visible).
// Throws io::InputError on an unreadable folder or ground truth.
TrackEvalReport evaluate_tracking_on_otb(const std::string& dir, const TrackEvalOptions& options,
                                         const vision::BoxDetector& detector = nullptr);

// The report's JSON: the loop's figures at the top level, every tracker under "trackers".
nlohmann::json to_json(const TrackEvalReport& report);

}  // namespace osr::eval
