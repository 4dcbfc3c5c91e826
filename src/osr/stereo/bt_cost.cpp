#include "osr/stereo/bt_cost.hpp"

#include <algorithm>
#include <optional>

#include "osr/core/error.hpp"
#include "osr/stereo/detail/parallel_rows.hpp"
#include "osr/stereo/detail/vector_clones.hpp"

namespace osr::stereo {
namespace {

constexpr int kCostChunkRows = 32;  // rows a thread takes at a time

// a − b, or 0 when b ≥ a (unsigned saturating, one instruction per 16/32 lanes).
inline std::uint8_t bt_saturating_sub(std::uint8_t a, std::uint8_t b) {
  return static_cast<std::uint8_t>(a > b ? a - b : 0);
}

// Raw (window 1) costs of one row into out[x·D1 + d]. The right scanline and its ranges are
// read reversed (index w−1−(x−d)) so that the loop over d reads them contiguously.
OSR_STEREO_VECTOR_CLONES void row_costs(
    const std::uint8_t* __restrict left, const std::uint8_t* __restrict right, int width, int d1,
    std::uint8_t* __restrict lo_l, std::uint8_t* __restrict hi_l, std::uint8_t* __restrict lo_rv,
    std::uint8_t* __restrict hi_rv, std::uint8_t* __restrict rv, std::uint8_t* __restrict out) {
  half_pixel_ranges(left, width, lo_l, hi_l);
  half_pixel_ranges(right, width, lo_rv, hi_rv);
  std::reverse_copy(right, right + width, rv);
  std::reverse(lo_rv, lo_rv + width);
  std::reverse(hi_rv, hi_rv + width);
  for (int x = 0; x < width; ++x) {
    const std::uint8_t il = left[x], ll = lo_l[x], hl = hi_l[x];
    std::uint8_t* __restrict c = out + static_cast<std::size_t>(x) * d1;
    const int k0 = width - 1 - x;  // reversed index of right pixel x − 0
    const int valid = std::min(d1, x + 1);
    for (int d = 0; d < valid; ++d) {
      const std::uint8_t a =
          std::max(bt_saturating_sub(lo_rv[k0 + d], il), bt_saturating_sub(il, hi_rv[k0 + d]));
      const std::uint8_t b =
          std::max(bt_saturating_sub(ll, rv[k0 + d]), bt_saturating_sub(rv[k0 + d], hl));
      c[d] = std::min(a, b);
    }
    // x − d < 0: right pixel 0, as bt_cost_volume documents.
    if (valid < d1) std::fill(c + valid, c + d1, c[valid - 1]);
  }
}

// out[i] = in[i] (8 → 16 bits).
OSR_STEREO_VECTOR_CLONES void widen_costs(const std::uint8_t* __restrict in, std::size_t n,
                                          std::uint16_t* __restrict out) {
  for (std::size_t i = 0; i < n; ++i) out[i] = in[i];
}

// out[i] += in[i].
OSR_STEREO_VECTOR_CLONES void add_costs(const std::uint8_t* __restrict in, std::size_t n,
                                        std::uint16_t* __restrict out) {
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::uint16_t>(out[i] + in[i]);
}

// out[i] += in[i], both 16 bits.
OSR_STEREO_VECTOR_CLONES void add_sums(const std::uint16_t* __restrict in, std::size_t n,
                                       std::uint16_t* __restrict out) {
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::uint16_t>(out[i] + in[i]);
}

}  // namespace

std::string CostOptions::validate() const {
  if (max_disparity < 1 || max_disparity > 255) return "max_disparity must be in [1, 255]";
  if (radius < 0 || radius > 7) return "radius must be in [0, 7]";
  if (threads < 1) return "threads must be >= 1";
  return "";
}

namespace {

// The range of pixel c between its neighbours a and b (see half_pixel_ranges).
inline void half_pixel_range(int a, int c, int b, std::uint8_t& lo, std::uint8_t& hi) {
  // I⁻ and I⁺ are the half-way values; with integer grey levels, round outward so the
  // interval never shrinks.
  const int minus_lo = (c + a) >> 1, minus_hi = (c + a + 1) >> 1;
  const int plus_lo = (c + b) >> 1, plus_hi = (c + b + 1) >> 1;
  lo = static_cast<std::uint8_t>(std::min(c, std::min(minus_lo, plus_lo)));
  hi = static_cast<std::uint8_t>(std::max(c, std::max(minus_hi, plus_hi)));
}

}  // namespace

void half_pixel_ranges(const std::uint8_t* row, int width, std::uint8_t* lo, std::uint8_t* hi) {
  if (width == 1) {
    lo[0] = hi[0] = row[0];
    return;
  }
  // The ends repeat their own value outside the row; the interior loop has no clamps.
  half_pixel_range(row[0], row[0], row[1], lo[0], hi[0]);
  for (int x = 1; x + 1 < width; ++x)
    half_pixel_range(row[x - 1], row[x], row[x + 1], lo[x], hi[x]);
  half_pixel_range(row[width - 2], row[width - 1], row[width - 1], lo[width - 1], hi[width - 1]);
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

CostRowStream::CostRowStream(const cv::Mat& left, const cv::Mat& right, const CostOptions& options)
    : left_(left),
      right_(right),
      w_(left.cols),
      h_(left.rows),
      d1_(options.max_disparity + 1),
      r_(options.radius),
      raw_(static_cast<std::size_t>(2 * options.radius + 1) * left.cols * d1_),
      slot_row_(static_cast<std::size_t>(2 * options.radius + 1), -1),
      lo_l_(left.cols),
      hi_l_(left.cols),
      lo_r_(left.cols),
      hi_r_(left.cols),
      right_rev_(left.cols),
      column_sum_(static_cast<std::size_t>(left.cols + 2 * options.radius) * d1_),
      out_(static_cast<std::size_t>(left.cols) * d1_) {}

const std::uint8_t* CostRowStream::raw_row(int y) {
  const int slot = y % (2 * r_ + 1);
  std::uint8_t* dst = raw_.data() + static_cast<std::size_t>(slot) * w_ * d1_;
  if (slot_row_[static_cast<std::size_t>(slot)] != y) {
    row_costs(left_.ptr<std::uint8_t>(y), right_.ptr<std::uint8_t>(y), w_, d1_, lo_l_.data(),
              hi_l_.data(), lo_r_.data(), hi_r_.data(), right_rev_.data(), dst);
    slot_row_[static_cast<std::size_t>(slot)] = y;
  }
  return dst;
}

const std::uint16_t* CostRowStream::row(int y) {
  // Vertical sum of 2r+1 raw rows (clamped at the borders) into the middle of a buffer with r
  // replicated columns each side, then the horizontal sum as 2r+1 whole-row shifted adds: long
  // loops without clamps, which the compiler vectorises.
  const std::size_t n = static_cast<std::size_t>(w_) * d1_, step = d1_;
  std::uint16_t* sum = column_sum_.data() + r_ * step;
  widen_costs(raw_row(std::clamp(y - r_, 0, h_ - 1)), n, sum);
  for (int k = -r_ + 1; k <= r_; ++k) add_costs(raw_row(std::clamp(y + k, 0, h_ - 1)), n, sum);
  if (r_ == 0) return sum;
  for (int j = 1; j <= r_; ++j) {
    std::copy(sum, sum + step, sum - j * step);
    std::copy(sum + n - step, sum + n, sum + n + (j - 1) * step);
  }
  std::uint16_t* out = out_.data();
  std::copy(column_sum_.data(), column_sum_.data() + n, out);
  for (int j = 1; j <= 2 * r_; ++j) add_sums(column_sum_.data() + j * step, n, out);
  return out;
}

CostVolume bt_cost_volume(const cv::Mat& left, const cv::Mat& right, const CostOptions& options) {
  require_valid(options, "bt_cost_volume");
  OSR_CHECK(left.type() == CV_8UC1 && right.type() == CV_8UC1,
            "bt_cost_volume: images must be CV_8UC1");
  OSR_CHECK(left.size() == right.size(), "bt_cost_volume: images must be of one size");
  OSR_CHECK(options.max_disparity < left.cols,
            "bt_cost_volume: max_disparity must be less than the image width");
  const int w = left.cols, h = left.rows, d1 = options.max_disparity + 1;
  const std::size_t row_size = static_cast<std::size_t>(w) * d1;
  CostVolume v;
  v.width = w;
  v.height = h;
  v.disparities = d1;
  v.window_area = (2 * options.radius + 1) * (2 * options.radius + 1);
  v.cost.resize(row_size * h);
  std::vector<std::optional<CostRowStream>> streams(static_cast<std::size_t>(options.threads));
  detail::parallel_chunks(h, options.threads, kCostChunkRows, [&](int worker, int y0, int y1) {
    auto& stream = streams[static_cast<std::size_t>(worker)];
    if (!stream) stream.emplace(left, right, options);
    for (int y = y0; y < y1; ++y) {
      const std::uint16_t* row = stream->row(y);
      std::copy(row, row + row_size, v.cost.begin() + static_cast<std::ptrdiff_t>(row_size * y));
    }
  });
  return v;
}

}  // namespace osr::stereo
