#include "osr/stereo/subpixel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/stereo/detail/parallel_rows.hpp"

namespace osr::stereo {
namespace {

constexpr int kSubpixelChunkRows = 32;  // rows a thread takes at a time

}  // namespace

std::string SubpixelOptions::validate() const {
  if (radius < 0 || radius > 10) return "radius must be in [0, 10]";
  if (iterations < 1 || iterations > 10) return "iterations must be in [1, 10]";
  if (max_window_range < 0) return "max_window_range must be >= 0";
  return "";
}

cv::Mat refine_subpixel(const cv::Mat& disparity, const cv::Mat& left, const cv::Mat& right,
                        const SubpixelOptions& options, int threads) {
  require_valid(options, "refine_subpixel");
  OSR_CHECK(disparity.type() == CV_16SC1 && left.type() == CV_8UC1 && right.type() == CV_8UC1 &&
                disparity.size() == left.size() && left.size() == right.size(),
            "refine_subpixel: CV_16SC1 disparity and CV_8UC1 images of one size");
  const int w = left.cols, h = left.rows;
  cv::Mat out;
  disparity.convertTo(out, CV_32F);
  cv::Mat eg(h, w, CV_32F), gg(h, w, CV_32F);
  const cv::Size window(2 * options.radius + 1, 2 * options.radius + 1);
  // The fit assumes one shift over its window; where the whole-pixel disparities inside it
  // span more than max_window_range (a depth edge, or holes) the pixel keeps its whole pixel.
  cv::Mat known_as_high = disparity.clone();
  known_as_high.setTo(std::numeric_limits<std::int16_t>::max(), disparity == 0);
  cv::Mat lowest, highest;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, window);
  cv::erode(known_as_high, lowest, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  cv::dilate(disparity, highest, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  const cv::Mat refinable = (highest - lowest) <= options.max_window_range;
  for (int it = 0; it < options.iterations; ++it) {
    detail::parallel_chunks(h, threads, kSubpixelChunkRows, [&](int, int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        const auto* l = left.ptr<std::uint8_t>(y);
        const auto* r = right.ptr<std::uint8_t>(y);
        const auto* d = out.ptr<float>(y);
        auto* peg = eg.ptr<float>(y);
        auto* pgg = gg.ptr<float>(y);
        for (int x = 0; x < w; ++x) {
          peg[x] = pgg[x] = 0.0f;
          if (!(d[x] > 0)) continue;
          const float xr = static_cast<float>(x) - d[x];
          const int x0 = static_cast<int>(std::floor(xr));
          if (x0 < 1 || x0 + 2 >= w) continue;
          const float t = xr - static_cast<float>(x0);
          const float v = (1 - t) * r[x0] + t * r[x0 + 1];
          // Slope of the interpolated line there, central differences blended the same way.
          const float g0 = 0.5f * (r[x0 + 1] - r[x0 - 1]), g1 = 0.5f * (r[x0 + 2] - r[x0]);
          const float g = (1 - t) * g0 + t * g1;
          const float e = static_cast<float>(l[x]) - v;
          peg[x] = e * g;
          pgg[x] = g * g;
        }
      }
    });
    cv::boxFilter(eg, eg, -1, window, cv::Point(-1, -1), false, cv::BORDER_REPLICATE);
    cv::boxFilter(gg, gg, -1, window, cv::Point(-1, -1), false, cv::BORDER_REPLICATE);
    detail::parallel_chunks(h, threads, kSubpixelChunkRows, [&](int, int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        auto* d = out.ptr<float>(y);
        const auto* ok = refinable.ptr<std::uint8_t>(y);
        const auto* base = disparity.ptr<std::int16_t>(y);
        const auto* peg = eg.ptr<float>(y);
        const auto* pgg = gg.ptr<float>(y);
        for (int x = 0; x < w; ++x) {
          if (!ok[x] || !(d[x] > 0) || !(pgg[x] > 1e-3f)) continue;
          // I_R(x − d − Δ) ≈ I_R(x − d) − Δ·g, so the least-squares Δ of e + Δ·g = 0 over the
          // window is −Σeg / Σgg.
          const float step = peg[x] / pgg[x];
          const float lo = static_cast<float>(base[x]) - 0.5f,
                      hi = static_cast<float>(base[x]) + 0.5f;
          d[x] = std::clamp(d[x] - step, std::max(lo, 0.01f), hi);
        }
      }
    });
  }
  return out;
}

}  // namespace osr::stereo
