#pragma once
// The montage of issue 11 (`osr eval detect --voc DIR --montage FILE.png`): simulated litter
// beside real bottles at the same size, to see what the simulator gets wrong.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "osr/eval/detect_scenes.hpp"
#include "osr/io/voc_annotation.hpp"

namespace osr::eval {

struct MontageOptions {
  int per_row = 8;               // crops in each row
  int side = 96;                 // each crop, pixels
  std::uint64_t first_seed = 1;  // street scenes searched from this seed on (tuning seeds)
  int max_scenes = 60;           // at most this many scenes are rendered
  std::string cache_dir;         // rendered scenes kept here ("" = none)
  StreetLook look;               // not plain: a row of the same objects with this look too
  std::string validate() const;
};

// Rows of square crops (the box and a margin, grey beyond the image) on a white sheet: the
// top row simulated litter from street scenes' truth boxes (wholly in view, mostly visible,
// the nearer ones: one per scene); with a look, below it the same objects with that look
// (worn); the bottom row the photos' boxes (photos evenly spaced through the list). Throws
// InvalidOptions on bad options, io::InputError on an unreadable photo.
cv::Mat sim_vs_real_montage(const std::vector<io::VocAnnotation>& photos,
                            const MontageOptions& options);

}  // namespace osr::eval
