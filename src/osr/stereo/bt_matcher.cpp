#include "osr/stereo/bt_matcher.hpp"

#include <cstdint>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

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

struct Views {
  cv::Mat left, right;  // CV_16SC1 whole-pixel disparities; `right` only with the check
};

// Streams the cost rows of each thread's band and matches every row in the left view and, for
// the left–right check, in the mirrored right view; then the post-processing of each.
Views match_views(const cv::Mat& l, const cv::Mat& r, const MatcherOptions& o) {
  const int w = l.cols, h = l.rows;
  const CostOptions co{.max_disparity = o.max_disparity, .radius = o.cost_radius, .threads = 1};
  cv::Mat lf, rf;  // the mirrored pair: flip(right) as the left image, flip(left) as the right
  if (o.left_right_check) {
    cv::flip(r, lf, 1);
    cv::flip(l, rf, 1);
  }
  Views v;
  v.left.create(h, w, CV_16SC1);
  cv::Mat right_mirrored(h, w, CV_16SC1);
  detail::parallel_bands(h, o.threads, [&](int y0, int y1) {
    CostRowStream stream(l, r, co);
    // The right view's costs straight from the mirrored pair: BT's dissimilarity is symmetric,
    // so these are the left view's re-indexed (but computed contiguously, not gathered).
    std::optional<CostRowStream> mirrored;
    if (o.left_right_check) mirrored.emplace(lf, rf, co);
    ScanlineWorkspace ws;
    std::vector<std::uint8_t> matched(static_cast<std::size_t>(w));  // not needed here
    for (int y = y0; y < y1; ++y) {
      match_scanline(stream.row(y), w, stream.disparities(), stream.window_area(),
                     l.ptr<std::uint8_t>(y), r.ptr<std::uint8_t>(y), o.scanline, ws,
                     v.left.ptr<std::int16_t>(y), matched.data());
      if (!mirrored) continue;
      match_scanline(mirrored->row(y), w, mirrored->disparities(), mirrored->window_area(),
                     lf.ptr<std::uint8_t>(y), rf.ptr<std::uint8_t>(y), o.scanline, ws,
                     right_mirrored.ptr<std::int16_t>(y), matched.data());
    }
  });
  // The two views' post-processing, one thread each.
  const int views = o.left_right_check ? 2 : 1;
  detail::parallel_bands(views, o.threads, [&](int first, int last) {
    for (int view = first; view < last; ++view) {
      cv::Mat& disparity = view == 0 ? v.left : right_mirrored;
      if (o.postprocess)
        propagate_reliable_disparities(disparity, view == 0 ? l : lf, o.reliability);
      if (view == 1) cv::flip(right_mirrored, v.right, 1);
    }
  });
  return v;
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
  OSR_CHECK(left_gray.type() == CV_8UC1 && right_gray.type() == CV_8UC1 &&
                left_gray.size() == right_gray.size(),
            "match_view: CV_8UC1 images of one size");
  OSR_CHECK(left_gray.cols <= 32767, "match_view: images at most 32767 pixels wide");
  OSR_CHECK(options.max_disparity < left_gray.cols,
            "match_view: max_disparity must be less than the image width");
  MatcherOptions one_view = options;
  one_view.left_right_check = false;
  return match_views(left_gray, right_gray, one_view).left;
}

cv::Mat match_stereo(const cv::Mat& left, const cv::Mat& right, const MatcherOptions& options) {
  require_valid(options, "match_stereo");
  OSR_CHECK(left.size() == right.size(), "match_stereo: images must be of one size");
  OSR_CHECK(left.cols <= 32767, "match_stereo: images at most 32767 pixels wide");
  OSR_CHECK(options.max_disparity < left.cols,
            "match_stereo: max_disparity must be less than the image width");
  const cv::Mat l = to_gray(left), r = to_gray(right);
  Views views = match_views(l, r, options);
  cv::Mat& disparity = views.left;
  if (options.left_right_check) {
    for (int y = 0; y < disparity.rows; ++y) {
      auto* dl = disparity.ptr<std::int16_t>(y);
      const auto* dr = views.right.ptr<std::int16_t>(y);
      for (int x = 0; x < disparity.cols; ++x) {
        const int xr = x - dl[x];
        if (xr < 0 || std::abs(dr[xr] - dl[x]) > options.left_right_tolerance) dl[x] = 0;
      }
    }
  }
  if (options.subpixel)
    return refine_subpixel(disparity, l, r, options.subpixel_options, options.threads);
  cv::Mat out;
  disparity.convertTo(out, CV_32F);
  return out;
}

}  // namespace osr::stereo
