#include "osr/eval/stereo_baselines.hpp"

#include <opencv2/calib3d.hpp>

namespace osr::eval {

cv::Mat opencv_disparity(const cv::Mat& left, const cv::Mat& right, int max_disparity,
                         OpenCvMatcher matcher) {
  const int disparities = (max_disparity + 1 + 15) / 16 * 16;
  cv::Mat fixed;  // CV_16S, disparity × 16
  if (matcher == OpenCvMatcher::kBm) {
    auto bm = cv::StereoBM::create(disparities, 9);
    bm->setPreFilterCap(31);
    bm->setTextureThreshold(10);
    bm->setUniquenessRatio(15);
    bm->setSpeckleWindowSize(100);
    bm->setSpeckleRange(32);
    bm->setDisp12MaxDiff(1);
    bm->compute(left, right, fixed);
  } else {
    const int block = 5;
    auto sgbm = cv::StereoSGBM::create(
        0, disparities, block, 8 * block * block, 32 * block * block, 1, 63, 10, 100, 32,
        matcher == OpenCvMatcher::kSgbm ? cv::StereoSGBM::MODE_SGBM
                                        : cv::StereoSGBM::MODE_SGBM_3WAY);
    sgbm->compute(left, right, fixed);
  }
  cv::Mat out;
  fixed.convertTo(out, CV_32F, 1.0 / 16.0);
  out.setTo(0, out < 0);
  return out;
}

}  // namespace osr::eval
