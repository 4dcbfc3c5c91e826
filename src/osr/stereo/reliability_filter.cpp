#include "osr/stereo/reliability_filter.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "osr/core/error.hpp"

namespace osr::stereo {
namespace {

// A strided view of one column or one row of the maps.
struct Line {
  std::int16_t* disparity;
  const std::uint8_t* gradient;  // 1: an intensity gradient across the line's direction
  int length;
  int step;
  std::int16_t& d(int i) const { return disparity[static_cast<std::ptrdiff_t>(i) * step]; }
  bool edge(int i) const { return gradient[static_cast<std::ptrdiff_t>(i) * step] != 0; }
};

// Spreads reliable runs of one line (§8.4 step 4), reading the line as it was before.
void propagate_line(const Line& line, const ReliabilityOptions& o, std::vector<std::int16_t>& src,
                    std::vector<int>& reliability) {
  const int n = line.length;
  src.resize(n);
  reliability.resize(n);
  for (int i = 0; i < n; ++i) src[i] = line.d(i);
  for (int i = 0; i < n;) {  // reliability = run length of equal disparity
    int j = i;
    while (j < n && src[j] == src[i]) ++j;
    std::fill(reliability.begin() + i, reliability.begin() + j, j - i);
    i = j;
  }
  auto spread = [&](int from, int to_step, std::int16_t value, int rel) {
    for (int q = from; q >= 0 && q < n; q += to_step) {
      if (line.edge(q)) break;
      if (src[q] < value && reliability[q] >= o.highly_reliable) break;
      if (rel < o.slightly_reliable && src[q] == value + 1) break;
      if (reliability[q] >= rel) break;  // only into less reliable pixels
      line.d(q) = value;
    }
  };
  for (int i = 0; i < n;) {
    const int rel = reliability[i];
    const std::int16_t value = src[i];
    if (rel >= o.moderately_reliable && value > 0) {
      // The run spreads from its ends; its own gradient-free pixels are its sources.
      int first = i, last = i + rel - 1;
      while (first <= last && line.edge(first)) ++first;
      while (last >= first && line.edge(last)) --last;
      if (first <= last && first == i) spread(i - 1, -1, value, rel);
      if (first <= last && last == i + rel - 1) spread(i + rel, +1, value, rel);
    }
    i += rel;
  }
}

// Gradient across columns (vertical: rows y−1..y+1) or across rows (horizontal), kept only
// where both neighbours along the other direction have one too.
cv::Mat gradient_map(const cv::Mat& image, int threshold, bool vertical) {
  const int w = image.cols, h = image.rows;
  cv::Mat raw(h, w, CV_8UC1), kept(h, w, CV_8UC1);
  auto varies = [threshold](int a, int b, int c) {
    return static_cast<std::uint8_t>(std::max(a, std::max(b, c)) - std::min(a, std::min(b, c)) >=
                                     threshold);
  };
  // Rows and columns past the image repeat its border; the interior loops have no clamps.
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* up = image.ptr<std::uint8_t>(std::max(0, y - 1));
    const std::uint8_t* mid = image.ptr<std::uint8_t>(y);
    const std::uint8_t* down = image.ptr<std::uint8_t>(std::min(h - 1, y + 1));
    std::uint8_t* out = raw.ptr<std::uint8_t>(y);
    if (vertical) {
      for (int x = 0; x < w; ++x) out[x] = varies(up[x], mid[x], down[x]);
    } else if (w == 1) {
      out[0] = varies(mid[0], mid[0], mid[0]);
    } else {
      out[0] = varies(mid[0], mid[0], mid[1]);
      for (int x = 1; x + 1 < w; ++x) out[x] = varies(mid[x - 1], mid[x], mid[x + 1]);
      out[w - 1] = varies(mid[w - 2], mid[w - 1], mid[w - 1]);
    }
  }
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* mid = raw.ptr<std::uint8_t>(y);
    const std::uint8_t* up = raw.ptr<std::uint8_t>(std::max(0, y - 1));
    const std::uint8_t* down = raw.ptr<std::uint8_t>(std::min(h - 1, y + 1));
    std::uint8_t* out = kept.ptr<std::uint8_t>(y);
    if (!vertical) {
      for (int x = 0; x < w; ++x) out[x] = mid[x] & up[x] & down[x];
    } else if (w == 1) {
      out[0] = mid[0];
    } else {
      out[0] = mid[0] & mid[1];
      for (int x = 1; x + 1 < w; ++x) out[x] = mid[x] & mid[x - 1] & mid[x + 1];
      out[w - 1] = mid[w - 1] & mid[w - 2];
    }
  }
  return kept;
}

}  // namespace

std::string ReliabilityOptions::validate() const {
  if (highly_reliable < 1) return "highly_reliable must be >= 1";
  if (moderately_reliable < 1) return "moderately_reliable must be >= 1";
  if (slightly_reliable < 1) return "slightly_reliable must be >= 1";
  if (gradient_threshold < 0 || gradient_threshold > 255)
    return "gradient_threshold must be in [0, 255]";
  return "";
}

void propagate_reliable_disparities(cv::Mat& disparity, const cv::Mat& left,
                                    const ReliabilityOptions& options) {
  require_valid(options, "propagate_reliable_disparities");
  OSR_CHECK(disparity.type() == CV_16SC1 && left.type() == CV_8UC1 &&
                disparity.size() == left.size() && disparity.isContinuous(),
            "propagate_reliable_disparities: a CV_16SC1 disparity and a CV_8UC1 image of one "
            "size");
  const int w = disparity.cols, h = disparity.rows;
  // Step 1: isolated errors, where the pixels above and below agree.
  const cv::Mat before = disparity.clone();
  for (int y = 1; y + 1 < h; ++y) {
    const std::int16_t* up = before.ptr<std::int16_t>(y - 1);
    const std::int16_t* down = before.ptr<std::int16_t>(y + 1);
    std::int16_t* d = disparity.ptr<std::int16_t>(y);
    for (int x = 0; x < w; ++x) d[x] = up[x] == down[x] ? up[x] : d[x];
  }
  std::vector<std::int16_t> src;
  std::vector<int> reliability;
  const cv::Mat vertical = gradient_map(left, options.gradient_threshold, true);
  for (int x = 0; x < w; ++x)
    propagate_line({disparity.ptr<std::int16_t>(0) + x, vertical.ptr<std::uint8_t>(0) + x, h, w},
                   options, src, reliability);
  const cv::Mat horizontal = gradient_map(left, options.gradient_threshold, false);
  for (int y = 0; y < h; ++y)
    propagate_line({disparity.ptr<std::int16_t>(y), horizontal.ptr<std::uint8_t>(y), w, 1}, options,
                   src, reliability);
}

}  // namespace osr::stereo
