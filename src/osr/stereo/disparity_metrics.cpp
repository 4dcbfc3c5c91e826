#include "osr/stereo/disparity_metrics.hpp"

#include <cmath>

#include "osr/core/error.hpp"

namespace osr::stereo {

DisparityScore score_disparity(const cv::Mat& disparity, const cv::Mat& truth,
                               const cv::Mat& mask) {
  OSR_CHECK(
      disparity.type() == CV_32FC1 && truth.type() == CV_32FC1 && disparity.size() == truth.size(),
      "score_disparity: CV_32FC1 disparity and truth of one size");
  OSR_CHECK(mask.empty() || (mask.type() == CV_8UC1 && mask.size() == truth.size()),
            "score_disparity: the mask must be CV_8UC1 of the truth's size");
  long evaluated = 0, bad1 = 0, bad2 = 0, covered = 0;
  for (int y = 0; y < truth.rows; ++y)
    for (int x = 0; x < truth.cols; ++x) {
      const float t = truth.at<float>(y, x);
      if (!(t > 0) || (!mask.empty() && !mask.at<std::uint8_t>(y, x))) continue;
      ++evaluated;
      const float d = disparity.at<float>(y, x);
      const bool known = d > 0;
      covered += known;
      const double e = known ? std::abs(d - t) : 1e9;
      bad1 += e > 1.0;
      bad2 += e > 2.0;
    }
  DisparityScore s;
  s.evaluated = static_cast<int>(evaluated);
  if (evaluated > 0) {
    s.bad1 = static_cast<double>(bad1) / evaluated;
    s.bad2 = static_cast<double>(bad2) / evaluated;
    s.coverage = static_cast<double>(covered) / evaluated;
  }
  return s;
}

}  // namespace osr::stereo
