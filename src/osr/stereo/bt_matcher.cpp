#include "osr/stereo/bt_matcher.hpp"

#include <algorithm>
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

constexpr int kMatchChunkRows = 24;  // rows a thread takes at a time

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

// The right view of one row's matching in mirrored coordinates (x' = w−1−x_right): the DP
// pairs the two scanlines symmetrically (BT's cost, the occlusion penalty and the intensity
// variation gates treat both images alike), so the right image's matches are the left's read
// from the other side, as OpenCV's SGBM reads its right view from the same cost volume; the
// unmatched right pixels get the smaller neighbouring disparity, as in the left view.
void mirrored_right_row(const std::int16_t* disparity, const std::uint8_t* matched, int w,
                        std::int16_t* out, std::uint8_t* out_matched) {
  std::fill(out_matched, out_matched + w, std::uint8_t{0});
  for (int x = 0; x < w; ++x) {
    if (!matched[x]) continue;
    const int xm = w - 1 - (x - disparity[x]);
    out[xm] = disparity[x];
    out_matched[xm] = 1;
  }
  fill_occlusions(w, out, out_matched);
}

// Streams the cost rows of each thread's band and matches every row; the left–right check's
// right view comes from the same matching. Then the post-processing of each view.
Views match_views(const cv::Mat& l, const cv::Mat& r, const MatcherOptions& o) {
  const int w = l.cols, h = l.rows;
  const CostOptions co{.max_disparity = o.max_disparity, .radius = o.cost_radius, .threads = 1};
  cv::Mat lf;  // the mirrored right image, the right view's post-processing reads its gradients
  if (o.left_right_check) cv::flip(r, lf, 1);
  Views v;
  v.left.create(h, w, CV_16SC1);
  cv::Mat right_mirrored(h, w, CV_16SC1);
  // Each thread's cost stream and scratch rows, made on its first chunk. A chunk starts its
  // stream afresh (2r raw rows again), the price of the shared counter.
  struct Scratch {
    CostRowStream stream;
    ScanlineWorkspace ws;
    std::vector<std::uint8_t> matched, matched_right;
  };
  std::vector<std::optional<Scratch>> scratch(static_cast<std::size_t>(o.threads));
  detail::parallel_chunks(h, o.threads, kMatchChunkRows, [&](int worker, int y0, int y1) {
    auto& s = scratch[static_cast<std::size_t>(worker)];
    if (!s) {
      s.emplace(Scratch{
          CostRowStream(l, r, co), {}, std::vector<std::uint8_t>(w), std::vector<std::uint8_t>(w)});
    }
    for (int y = y0; y < y1; ++y) {
      match_scanline(s->stream.row(y), w, s->stream.disparities(), s->stream.window_area(),
                     l.ptr<std::uint8_t>(y), r.ptr<std::uint8_t>(y), o.scanline, s->ws,
                     v.left.ptr<std::int16_t>(y), s->matched.data());
      if (o.left_right_check)
        mirrored_right_row(v.left.ptr<std::int16_t>(y), s->matched.data(), w,
                           right_mirrored.ptr<std::int16_t>(y), s->matched_right.data());
    }
  });
  // The two views' post-processing, one thread each.
  const int views = o.left_right_check ? 2 : 1;
  detail::parallel_chunks(views, o.threads, 1, [&](int, int first, int last) {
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
    // The holes take the smaller disparity of their row's nearest known pixels (the
    // background), as the DP's occlusions do: a dense map, whose guesses the target's 3-D
    // measurement may leave out (fill_holes = false).
    if (options.fill_holes) {
      std::vector<std::uint8_t> known(static_cast<std::size_t>(disparity.cols));
      for (int y = 0; y < disparity.rows; ++y) {
        auto* dl = disparity.ptr<std::int16_t>(y);
        for (int x = 0; x < disparity.cols; ++x) known[x] = dl[x] != 0;
        fill_occlusions(disparity.cols, dl, known.data());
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
