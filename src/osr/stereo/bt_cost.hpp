#pragma once
// The Birchfield–Tomasi sampling-insensitive dissimilarity (ALGORITHMS.md §8.2) and the cost
// volume of a rectified pair built from it: for every left pixel (x, y) and disparity d the
// dissimilarity of left pixel x and right pixel x − d (x_right = x_left − d), optionally
// summed over a small square window (our option; radius 0 is the paper's pixel-to-pixel cost).

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace osr::stereo {

// The range [lo, hi] that the linear interpolation of a scanline takes within half a pixel of
// each pixel (I⁻, I, I⁺ of §8.2). `lo` and `hi` get `width` entries.
void half_pixel_ranges(const std::uint8_t* row, int width, std::uint8_t* lo, std::uint8_t* hi);

// One-sided d̄: how far `value` lies outside [lo, hi].
inline int bt_outside(int value, int lo, int hi) {
  const int below = lo - value, above = value - hi;
  return below > 0 ? below : (above > 0 ? above : 0);
}

// The symmetric dissimilarity d(x_L, x_R) = min(d̄(x_L, x_R), d̄(x_R, x_L)) of two scanlines of
// `width` pixels. Preconditions: 0 ≤ xl, xr < width.
int bt_dissimilarity(const std::uint8_t* left, const std::uint8_t* right, int width, int xl,
                     int xr);

struct CostOptions {
  int max_disparity = 63;  // D: disparities 0 … D are searched
  int radius = 1;          // window (2r+1)²; 0: pixel-to-pixel
  int threads = 2;         // rows are split between threads
  std::string validate() const;
};

// cost(x, y, d) for d ∈ [0, D]; a right pixel left of the image (x − d < 0) is clamped to
// column 0, so every entry is defined; matchers must not use those cells.
struct CostVolume {
  int width = 0, height = 0, disparities = 0;  // disparities = D + 1
  int window_area = 1;                         // pixels summed per entry
  std::vector<std::uint16_t> cost;             // [(y·width + x)·disparities + d]

  const std::uint16_t* row(int y) const {
    return cost.data() + static_cast<std::size_t>(y) * width * disparities;
  }
  std::uint16_t at(int x, int y, int d) const {
    return row(y)[static_cast<std::size_t>(x) * disparities + d];
  }
};

// The rows of that volume one at a time, for rows in increasing order (a band of a thread):
// only 2r+1 raw rows are kept, so the matcher never holds the whole volume.
class CostRowStream {
 public:
  // Options and images as bt_cost_volume's (checked there; here they must be valid).
  CostRowStream(const cv::Mat& left, const cv::Mat& right, const CostOptions& options);
  // Row y of the volume ([x·disparities + d]); valid until the next call.
  const std::uint16_t* row(int y);
  int disparities() const { return d1_; }
  int window_area() const { return (2 * r_ + 1) * (2 * r_ + 1); }

 private:
  const std::uint8_t* raw_row(int y);
  cv::Mat left_, right_;
  int w_, h_, d1_, r_;
  std::vector<std::uint8_t> raw_;  // 2r+1 slots of w·d1
  std::vector<int> slot_row_;      // which image row each slot holds (−1: none)
  std::vector<std::uint8_t> lo_l_, hi_l_, lo_r_, hi_r_, right_rev_;  // right ones reversed
  std::vector<std::uint16_t> column_sum_;  // (w + 2r)·d1: r replicated columns each side
  std::vector<std::uint16_t> out_;
};

// The volume of a rectified CV_8UC1 pair of equal size. Throws osr::InvalidOptions on bad
// options, osr::ContractViolation when the images are not CV_8UC1 of one size or D ≥ width.
CostVolume bt_cost_volume(const cv::Mat& left, const cv::Mat& right, const CostOptions& options);

}  // namespace osr::stereo
