#include "osr/stereo/bt_matcher.hpp"

#include <cstdint>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/stereo/bt_cost.hpp"
#include "osr/stereo/detail/parallel_rows.hpp"

namespace osr::stereo {
namespace {

cv::Mat to_gray(const cv::Mat& image) {
  OSR_CHECK(image.type() == CV_8UC1 || image.type() == CV_8UC3,
            "match_stereo: images must be CV_8UC1 or CV_8UC3");
  if (image.type() == CV_8UC1) return image;
  cv::Mat gray;
  cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

// Scanlines of a volume, then the post-processing.
cv::Mat disparities_of(const CostVolume& volume, const cv::Mat& left, const cv::Mat& right,
                       const MatcherOptions& o) {
  cv::Mat disparity(left.rows, left.cols, CV_16SC1);
  cv::Mat matched(left.rows, left.cols, CV_8UC1);
  detail::parallel_bands(left.rows, o.threads, [&](int y0, int y1) {
    ScanlineWorkspace ws;
    for (int y = y0; y < y1; ++y)
      match_scanline(volume.row(y), volume.width, volume.disparities, volume.window_area,
                     left.ptr<std::uint8_t>(y), right.ptr<std::uint8_t>(y), o.scanline, ws,
                     disparity.ptr<std::int16_t>(y), matched.ptr<std::uint8_t>(y));
  });
  if (o.postprocess) propagate_reliable_disparities(disparity, left, o.reliability);
  return disparity;
}

CostOptions cost_options(const MatcherOptions& o) {
  return {.max_disparity = o.max_disparity, .radius = o.cost_radius, .threads = o.threads};
}

}  // namespace

std::string MatcherOptions::validate() const {
  if (auto why = cost_options(*this).validate(); !why.empty()) return why;
  if (auto why = scanline.validate(); !why.empty()) return "scanline: " + why;
  if (auto why = reliability.validate(); !why.empty()) return "reliability: " + why;
  if (auto why = subpixel_options.validate(); !why.empty()) return "subpixel: " + why;
  if (left_right_tolerance < 0) return "left_right_tolerance must be >= 0";
  return "";
}

cv::Mat match_view(const cv::Mat& left_gray, const cv::Mat& right_gray,
                   const MatcherOptions& options) {
  require_valid(options, "match_view");
  const CostVolume volume = bt_cost_volume(left_gray, right_gray, cost_options(options));
  return disparities_of(volume, left_gray, right_gray, options);
}

cv::Mat match_stereo(const cv::Mat& left, const cv::Mat& right, const MatcherOptions& options) {
  require_valid(options, "match_stereo");
  OSR_CHECK(left.size() == right.size(), "match_stereo: images must be of one size");
  OSR_CHECK(options.max_disparity < left.cols,
            "match_stereo: max_disparity must be less than the image width");
  const cv::Mat l = to_gray(left), r = to_gray(right);
  const CostVolume volume = bt_cost_volume(l, r, cost_options(options));
  cv::Mat disparity = disparities_of(volume, l, r, options);
  if (options.left_right_check) {
    cv::Mat lf, rf;
    cv::flip(r, lf, 1);
    cv::flip(l, rf, 1);
    cv::Mat right_view;
    cv::flip(disparities_of(mirrored_right_view(volume, options.threads), lf, rf, options),
             right_view, 1);
    for (int y = 0; y < disparity.rows; ++y) {
      auto* dl = disparity.ptr<std::int16_t>(y);
      const auto* dr = right_view.ptr<std::int16_t>(y);
      for (int x = 0; x < disparity.cols; ++x) {
        const int xr = x - dl[x];
        if (xr < 0 || std::abs(dr[xr] - dl[x]) > options.left_right_tolerance) dl[x] = 0;
      }
    }
  }
  if (options.subpixel) return refine_subpixel(disparity, l, r, options.subpixel_options);
  cv::Mat out;
  disparity.convertTo(out, CV_32F);
  return out;
}

}  // namespace osr::stereo
