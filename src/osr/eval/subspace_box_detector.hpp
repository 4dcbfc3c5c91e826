#pragma once
// Today's eigenspace detector as the track loop's detector (vision::BoxDetector): the frame to
// luminance, SubspaceDetector::detect, the object boxes. The loop does not know which detector
// it runs; this is where one is chosen.

#include <opencv2/core.hpp>

#include "osr/vision/eigen_model.hpp"
#include "osr/vision/subspace_detector.hpp"
#include "osr/vision/track_loop.hpp"

namespace osr::eval {

// A detector for BGR frames of `frame_size` (and, made on first use, for any other image size
// the loop hands it: the regions it searches while tracking). Images smaller than the model's
// template give no boxes. Throws InvalidOptions on invalid detector options or model.
vision::BoxDetector subspace_box_detector(const vision::EigenModel& model, cv::Size frame_size,
                                          const vision::DetectorOptions& options = {});

}  // namespace osr::eval
