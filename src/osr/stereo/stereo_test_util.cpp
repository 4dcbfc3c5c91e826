#include "stereo_test_util.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

namespace osr::stereo::testing {
namespace {

struct Layer {
  cv::Rect region;   // in left-image coordinates; the background covers everything
  double d0, slope;  // disparity d0 + slope·x
  cv::Mat texture;   // CV_32F, indexed by left-image coordinates
  double disparity(double x) const { return d0 + slope * x; }
};

float sample(const cv::Mat& t, int y, double x) {
  const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, t.cols - 2);
  const double f = std::clamp(x - x0, 0.0, 1.0);
  return static_cast<float>((1 - f) * t.at<float>(y, x0) + f * t.at<float>(y, x0 + 1));
}

}  // namespace

LayeredPair layered_pair(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  auto texture = [&] {
    cv::Mat t(height, width + 64, CV_32F);
    std::uniform_real_distribution<float> u(20, 235);
    for (int y = 0; y < t.rows; ++y)
      for (int x = 0; x < t.cols; ++x) t.at<float>(y, x) = u(rng);
    cv::GaussianBlur(t, t, cv::Size(5, 5), 1.0);
    return t;
  };
  const std::array<Layer, 4> layers = {
      Layer{cv::Rect(0, 0, width, height), 6.0, 0.02, texture()},
      Layer{cv::Rect(width / 5, height / 6, width / 4, height / 2), 22.0, 0.0, texture()},
      Layer{cv::Rect(width / 2, height / 3, width / 3, height / 2), 14.0, 0.0, texture()},
      Layer{cv::Rect(width / 3, 2 * height / 3, width / 5, height / 5), 30.0, 0.0, texture()}};
  // The visible layer of a left pixel: the nearest (largest disparity) covering it.
  auto visible = [&](int x, int y) {
    int best = 0;
    for (int k = 1; k < static_cast<int>(layers.size()); ++k)
      if (layers[k].region.contains({x, y}) && layers[k].disparity(x) > layers[best].disparity(x))
        best = k;
    return best;
  };
  LayeredPair p;
  p.left.create(height, width, CV_8UC1);
  p.right.create(height, width, CV_8UC1);
  p.truth.create(height, width, CV_32F);
  cv::Mat layer_of(height, width, CV_32S);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int k = visible(x, y);
      layer_of.at<int>(y, x) = k;
      p.left.at<std::uint8_t>(y, x) =
          cv::saturate_cast<std::uint8_t>(layers[k].texture.at<float>(y, x));
      p.truth.at<float>(y, x) = static_cast<float>(layers[k].disparity(x));
    }
  // Right pixel xr sees, of the layers whose region covers x = xr + d, the nearest.
  for (int y = 0; y < height; ++y)
    for (int xr = 0; xr < width; ++xr) {
      int best = -1;
      double best_x = 0;
      for (int k = 0; k < static_cast<int>(layers.size()); ++k) {
        // x = xr + d0 + slope·x → x = (xr + d0) / (1 − slope)
        const double x = (xr + layers[k].d0) / (1.0 - layers[k].slope);
        const bool covers =
            k == 0 || layers[k].region.contains({static_cast<int>(std::lround(x)), y});
        if (covers && (best < 0 || layers[k].disparity(x) > layers[best].disparity(best_x))) {
          best = k;
          best_x = x;
        }
      }
      p.right.at<std::uint8_t>(y, xr) =
          cv::saturate_cast<std::uint8_t>(sample(layers[best].texture, y, best_x));
    }
  // Evaluated: the match is visible (same layer seen by the right image at x − d), at least
  // 3 px from a change of layer, and its match inside the image.
  p.evaluate = cv::Mat(height, width, CV_8UC1, cv::Scalar(0));
  for (int y = 3; y < height - 3; ++y)
    for (int x = 3; x < width - 3; ++x) {
      const int k = layer_of.at<int>(y, x);
      bool ok = x - p.truth.at<float>(y, x) >= 3;
      for (int dy = -3; dy <= 3 && ok; ++dy)
        for (int dx = -3; dx <= 3 && ok; ++dx) ok = layer_of.at<int>(y + dy, x + dx) == k;
      if (!ok) continue;
      // Not occluded: no nearer layer covers a left pixel projecting to the same right pixel.
      const double xr = x - p.truth.at<float>(y, x);
      for (int j = 0; j < static_cast<int>(layers.size()) && ok; ++j) {
        if (layers[j].disparity(x) <= layers[k].disparity(x)) continue;
        const double xj = (xr + layers[j].d0) / (1.0 - layers[j].slope);
        ok = !layers[j].region.contains({static_cast<int>(std::lround(xj)), y});
        // a margin of 3 px around the occluder's edge
        ok = ok && !layers[j].region.contains({static_cast<int>(std::lround(xj)) + 3, y}) &&
             !layers[j].region.contains({static_cast<int>(std::lround(xj)) - 3, y});
      }
      p.evaluate.at<std::uint8_t>(y, x) = ok ? 1 : 0;
    }
  return p;
}

}  // namespace osr::stereo::testing
