#pragma once
// The eigenspace model for a person (`osr train --montage`).

#include <opencv2/core.hpp>
#include <vector>

#include "osr/vision/eigen_model.hpp"

namespace osr::draw {

// A montage for a person (the chapter's Fig. 5b): the top row shows u_0 and the first
// eigen-images, then pairs of rows with templates and their reconstructions from the K+1
// coefficients; each tile stretched to 0…255. CV_8UC1.
cv::Mat eigen_montage(const vision::EigenModel& model, const std::vector<cv::Mat>& templates,
                      int columns = 8);

}  // namespace osr::draw
