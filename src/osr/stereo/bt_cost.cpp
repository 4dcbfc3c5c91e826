#include "osr/stereo/bt_cost.hpp"

#include <algorithm>

#include "osr/core/error.hpp"
#include "osr/stereo/detail/parallel_rows.hpp"

namespace osr::stereo {
namespace {

// Raw (window 1) costs of one row into out[x·D1 + d].
void row_costs(const std::uint8_t* left, const std::uint8_t* right, int width, int d1,
               std::vector<std::uint8_t>& lo_l, std::vector<std::uint8_t>& hi_l,
               std::vector<std::uint8_t>& lo_r, std::vector<std::uint8_t>& hi_r,
               std::uint8_t* out) {
  half_pixel_ranges(left, width, lo_l.data(), hi_l.data());
  half_pixel_ranges(right, width, lo_r.data(), hi_r.data());
  for (int x = 0; x < width; ++x) {
    const int il = left[x], ll = lo_l[x], hl = hi_l[x];
    std::uint8_t* c = out + static_cast<std::size_t>(x) * d1;
    for (int d = 0; d < d1; ++d) {
      const int xr = std::max(0, x - d);
      const int a = bt_outside(il, lo_r[xr], hi_r[xr]);
      const int b = bt_outside(right[xr], ll, hl);
      c[d] = static_cast<std::uint8_t>(std::min(a, b));
    }
  }
}

}  // namespace

std::string CostOptions::validate() const {
  if (max_disparity < 1 || max_disparity > 255) return "max_disparity must be in [1, 255]";
  if (radius < 0 || radius > 7) return "radius must be in [0, 7]";
  if (threads < 1) return "threads must be >= 1";
  return "";
}

void half_pixel_ranges(const std::uint8_t* row, int width, std::uint8_t* lo, std::uint8_t* hi) {
  for (int x = 0; x < width; ++x) {
    const int c = row[x];
    const int left = x > 0 ? row[x - 1] : c, right = x + 1 < width ? row[x + 1] : c;
    // I⁻ and I⁺ are the half-way values; with integer grey levels, round outward so the
    // interval never shrinks.
    const int minus_lo = (c + left) >> 1, minus_hi = (c + left + 1) >> 1;
    const int plus_lo = (c + right) >> 1, plus_hi = (c + right + 1) >> 1;
    lo[x] = static_cast<std::uint8_t>(std::min({c, minus_lo, plus_lo}));
    hi[x] = static_cast<std::uint8_t>(std::max({c, minus_hi, plus_hi}));
  }
}

int bt_dissimilarity(const std::uint8_t* left, const std::uint8_t* right, int width, int xl,
                     int xr) {
  OSR_CHECK(xl >= 0 && xl < width && xr >= 0 && xr < width,
            "bt_dissimilarity: pixels must lie on the scanline");
  // The range of the interpolated line within half a pixel of x, from its three pixels.
  auto range = [width](const std::uint8_t* row, int x, int& lo, int& hi) {
    const std::uint8_t three[3] = {row[std::max(0, x - 1)], row[x],
                                   row[std::min(width - 1, x + 1)]};
    std::uint8_t lo3[3], hi3[3];
    half_pixel_ranges(three, 3, lo3, hi3);
    lo = lo3[1];
    hi = hi3[1];
  };
  int lo_r, hi_r, lo_l, hi_l;
  range(right, xr, lo_r, hi_r);
  range(left, xl, lo_l, hi_l);
  return std::min(bt_outside(left[xl], lo_r, hi_r), bt_outside(right[xr], lo_l, hi_l));
}

CostVolume bt_cost_volume(const cv::Mat& left, const cv::Mat& right, const CostOptions& options) {
  require_valid(options, "bt_cost_volume");
  OSR_CHECK(left.type() == CV_8UC1 && right.type() == CV_8UC1,
            "bt_cost_volume: images must be CV_8UC1");
  OSR_CHECK(left.size() == right.size(), "bt_cost_volume: images must be of one size");
  OSR_CHECK(options.max_disparity < left.cols,
            "bt_cost_volume: max_disparity must be less than the image width");
  const int w = left.cols, h = left.rows, d1 = options.max_disparity + 1, r = options.radius;
  const std::size_t row_size = static_cast<std::size_t>(w) * d1;
  CostVolume v;
  v.width = w;
  v.height = h;
  v.disparities = d1;
  v.window_area = (2 * r + 1) * (2 * r + 1);
  v.cost.resize(row_size * h);
  std::vector<std::uint8_t> raw(row_size * h);
  detail::parallel_bands(h, options.threads, [&](int y0, int y1) {
    std::vector<std::uint8_t> lo_l(w), hi_l(w), lo_r(w), hi_r(w);
    for (int y = y0; y < y1; ++y)
      row_costs(left.ptr<std::uint8_t>(y), right.ptr<std::uint8_t>(y), w, d1, lo_l, hi_l, lo_r,
                hi_r, raw.data() + row_size * y);
  });
  detail::parallel_bands(h, options.threads, [&](int y0, int y1) {
    std::vector<std::uint16_t> column_sum(row_size);
    for (int y = y0; y < y1; ++y) {
      // Vertical sum of 2r+1 rows (clamped at the borders), then horizontal.
      std::fill(column_sum.begin(), column_sum.end(), 0);
      for (int k = -r; k <= r; ++k) {
        const std::uint8_t* src = raw.data() + row_size * std::clamp(y + k, 0, h - 1);
        for (std::size_t i = 0; i < row_size; ++i) column_sum[i] += src[i];
      }
      std::uint16_t* out = v.cost.data() + row_size * y;
      if (r == 0) {
        std::copy(column_sum.begin(), column_sum.end(), out);
        continue;
      }
      for (int x = 0; x < w; ++x) {
        std::uint16_t* o = out + static_cast<std::size_t>(x) * d1;
        std::fill(o, o + d1, 0);
        for (int j = -r; j <= r; ++j) {
          const std::uint16_t* s =
              column_sum.data() + static_cast<std::size_t>(std::clamp(x + j, 0, w - 1)) * d1;
          for (int d = 0; d < d1; ++d) o[d] = static_cast<std::uint16_t>(o[d] + s[d]);
        }
      }
    }
  });
  return v;
}

CostVolume mirrored_right_view(const CostVolume& left_view, int threads) {
  CostVolume m = left_view;
  const int w = left_view.width, d1 = left_view.disparities;
  detail::parallel_bands(left_view.height, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const std::uint16_t* src = left_view.row(y);
      std::uint16_t* dst = m.cost.data() + static_cast<std::size_t>(y) * w * d1;
      for (int xm = 0; xm < w; ++xm)
        for (int d = 0; d < d1; ++d) {
          // Right pixel xr = W−1−xm matched with left pixel xr + d; beyond the image: clamp.
          const int xl = std::min(w - 1, w - 1 - xm + d);
          dst[static_cast<std::size_t>(xm) * d1 + d] = src[static_cast<std::size_t>(xl) * d1 + d];
        }
    }
  });
  return m;
}

}  // namespace osr::stereo
