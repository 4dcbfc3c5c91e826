#include "osr/vision/litter_proposals.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::vision {

std::string ProposalOptions::validate() const {
  if (ground_windows.empty()) return "ground_windows must not be empty";
  for (int w : ground_windows)
    if (w < 3) return "every ground window must be >= 3 pixels";
  if (!(lightness_contrast > 0) || !(colour_contrast > 0))
    return "lightness_contrast and colour_contrast must be > 0";
  if (work_width < 16) return "work_width must be >= 16";
  if (min_side < 1) return "min_side must be >= 1";
  if (!(max_side_fraction > 0 && max_side_fraction <= 1))
    return "max_side_fraction must lie in (0, 1]";
  if (!(dedupe_iou > 0 && dedupe_iou <= 1)) return "dedupe_iou must lie in (0, 1]";
  if (!(stack_overlap >= 0 && stack_overlap <= 1)) return "stack_overlap must lie in [0, 1]";
  if (!(stack_gap >= 0)) return "stack_gap must be >= 0";
  if (!(texture_gain >= 0)) return "texture_gain must be >= 0";
  return {};
}

namespace {

// Boxes of the 8-connected regions of `mask` (work pixels), scaled to frame pixels.
void add_regions(const cv::Mat& mask, double to_frame, cv::Size frame, const ProposalOptions& o,
                 std::vector<cv::Rect>& out) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const int max_w = static_cast<int>(o.max_side_fraction * frame.width);
  const int max_h = static_cast<int>(o.max_side_fraction * frame.height);
  for (int i = 1; i < n; ++i) {
    const cv::Rect r(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                     stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    const cv::Rect f(static_cast<int>(std::floor(r.x * to_frame)),
                     static_cast<int>(std::floor(r.y * to_frame)),
                     static_cast<int>(std::ceil(r.width * to_frame)),
                     static_cast<int>(std::ceil(r.height * to_frame)));
    const cv::Rect clipped = f & cv::Rect(0, 0, frame.width, frame.height);
    if (clipped.width < o.min_side || clipped.height < o.min_side) continue;
    if (clipped.width > max_w || clipped.height > max_h) continue;
    out.push_back(clipped);
  }
}

// Whether b continues a along one axis: their spans across it (start, length) overlap by
// `overlap` of the shorter and their spans along it lie at most `gap` × the longer apart.
bool continues(int a_across, int a_across_len, int b_across, int b_across_len, int a_along,
               int a_along_len, int b_along, int b_along_len, double overlap, double gap) {
  const int shared =
      std::min(a_across + a_across_len, b_across + b_across_len) - std::max(a_across, b_across);
  if (shared < overlap * std::min(a_across_len, b_across_len)) return false;
  const int apart =
      std::max(a_along, b_along) - std::min(a_along + a_along_len, b_along + b_along_len);
  return apart <= gap * std::max(a_along_len, b_along_len);
}

// Unions of boxes stacked one above the other, or side by side (ProposalOptions::stack_overlap,
// join_sideways).
std::vector<cv::Rect> stacked_unions(const std::vector<cv::Rect>& boxes, cv::Size frame,
                                     const ProposalOptions& o) {
  std::vector<cv::Rect> out;
  if (o.stack_overlap <= 0) return out;
  const int max_w = static_cast<int>(o.max_side_fraction * frame.width);
  const int max_h = static_cast<int>(o.max_side_fraction * frame.height);
  for (size_t i = 0; i < boxes.size(); ++i)
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      const cv::Rect& a = boxes[i];
      const cv::Rect& b = boxes[j];
      const bool stacked = continues(a.x, a.width, b.x, b.width, a.y, a.height, b.y, b.height,
                                     o.stack_overlap, o.stack_gap);
      const bool sideways =
          o.join_sideways && continues(a.y, a.height, b.y, b.height, a.x, a.width, b.x, b.width,
                                       o.stack_overlap, o.stack_gap);
      if (!stacked && !sideways) continue;
      const cv::Rect u = a | b;
      if (u == a || u == b || u.width > max_w || u.height > max_h) continue;
      out.push_back(u);
    }
  return out;
}

// The median of 13 × 13 cells of `step` pixels (the local mean of `src` in each, 8 bits:
// medianBlur's large kernels take no more), at the coarse size: a large median kernel on the
// full image would be slow.
cv::Mat coarse_median(const cv::Mat& src, int step) {
  cv::Mat coarse, median;
  cv::resize(src, coarse, cv::Size(std::max(1, src.cols / step), std::max(1, src.rows / step)), 0,
             0, cv::INTER_AREA);
  coarse.convertTo(coarse, CV_8U);  // a no-op for 8-bit input; contrasts stay below 255
  cv::medianBlur(coarse, median, 13);
  return median;
}

// The ground's own contrast around each pixel: the coarse median of `magnitude` (CV_32F, one
// per pixel; litter is rarer than ground, so it hardly raises its own estimate), at full size.
cv::Mat ground_texture(const cv::Mat& magnitude, int step) {
  cv::Mat median, out;
  coarse_median(magnitude, step).convertTo(median, CV_32F);
  cv::resize(median, out, magnitude.size(), 0, 0, cv::INTER_LINEAR);
  return out;
}

}  // namespace

std::vector<cv::Rect> litter_proposals(const cv::Mat& bgr, const ProposalOptions& o) {
  require_valid(o, "litter_proposals");
  OSR_CHECK(bgr.type() == CV_8UC3 && !bgr.empty(), "litter_proposals: a BGR 8-bit frame");
  const double to_work = std::min(1.0, static_cast<double>(o.work_width) / bgr.cols);
  cv::Mat small, lab;
  if (to_work < 1)
    cv::resize(bgr, small, cv::Size(), to_work, to_work, cv::INTER_AREA);
  else
    small = bgr;
  cv::cvtColor(small, lab, cv::COLOR_BGR2Lab);
  std::vector<cv::Mat> ch;
  cv::split(lab, ch);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3});
  std::vector<cv::Rect> boxes;
  for (int window : o.ground_windows) {
    const int coarse_step = std::max(1, static_cast<int>(std::lround(window * to_work / 12.0)));
    std::vector<cv::Mat> ground(3);
    for (int c = 0; c < 3; ++c) {
      cv::resize(coarse_median(ch[c], coarse_step), ground[c], small.size(), 0, 0,
                 cv::INTER_LINEAR);
    }
    cv::Mat dl, da, db;
    cv::subtract(ch[0], ground[0], dl, cv::noArray(), CV_16S);
    cv::subtract(ch[1], ground[1], da, cv::noArray(), CV_16S);
    cv::subtract(ch[2], ground[2], db, cv::noArray(), CV_16S);
    cv::Mat da_f, db_f, chroma;
    da.convertTo(da_f, CV_32F);
    db.convertTo(db_f, CV_32F);
    cv::magnitude(da_f, db_f, chroma);
    const double l_th = o.lightness_contrast * 255.0 / 100.0;
    std::vector<cv::Mat> masks;
    if (o.texture_gain > 0) {
      cv::Mat dl_f;
      dl.convertTo(dl_f, CV_32F);
      const cv::Mat th_l =
          cv::max(o.texture_gain * ground_texture(cv::abs(dl_f), coarse_step), l_th);
      const cv::Mat th_c =
          cv::max(o.texture_gain * ground_texture(chroma, coarse_step), o.colour_contrast);
      masks = {dl_f >= th_l, dl_f <= -th_l, chroma >= th_c};
    } else {
      masks = {dl >= l_th, dl <= -l_th, chroma >= o.colour_contrast};
    }
    cv::Mat any = masks[0] | masks[2];  // object-like: brighter or more colourful
    masks.push_back(any);
    for (cv::Mat& m : masks) {
      cv::morphologyEx(m, m, cv::MORPH_CLOSE, kernel);
      add_regions(m, 1.0 / to_work, bgr.size(), o, boxes);
    }
  }
  for (const cv::Rect& u : stacked_unions(boxes, bgr.size(), o)) boxes.push_back(u);
  // Drop repeats (the same blob seen by several masks or windows).
  std::vector<cv::Rect> unique;
  for (const cv::Rect& b : boxes) {
    bool repeat = false;
    for (const cv::Rect& u : unique)
      if (intersection_over_union(b, u) >= o.dedupe_iou) {
        repeat = true;
        break;
      }
    if (!repeat) unique.push_back(b);
  }
  return unique;
}

}  // namespace osr::vision
