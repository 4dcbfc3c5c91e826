#pragma once
// The quick-look of a simulated capture (`osr sim scene`'s quicklook.png).

#include <opencv2/core.hpp>

#include "osr/core/point_grid.hpp"
#include "osr/sim/truth.hpp"

namespace osr::draw {

// left | right (truth boxes drawn) | the grid's points seen from above in Σr (x up, y left),
// 5 m × 5 m, coloured by label, with the objects' true axes.
cv::Mat quicklook(const cv::Mat& left, const cv::Mat& right, const PointGrid& grid,
                  const sim::SceneTruth& truth);

}  // namespace osr::draw
