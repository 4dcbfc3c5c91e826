#include "osr/stereo/scanline_dp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace osr::stereo {
namespace {

constexpr std::int32_t kInf = std::numeric_limits<std::int32_t>::max() / 4;

enum Move : std::uint8_t {
  kStart = 0,           // the sequence starts here
  kMatch = 1,           // from (x−1, d)
  kLeftOcclusion = 2,   // from (src, d − (x−1−src)): left pixels src+1 … x−1 unmatched
  kRightOcclusion = 3,  // from (x−1, d' > d): right pixels skipped
};

// Gives the unmatched pixels between matches the smaller disparity of the two (background).
void fill_occlusions(int width, std::int16_t* disparity, const std::uint8_t* matched) {
  int last = -1;
  for (int x = 0; x < width; ++x) {
    if (!matched[x]) continue;
    const std::int16_t fill = last < 0 ? disparity[x] : std::min(disparity[last], disparity[x]);
    for (int q = last + 1; q < x; ++q) disparity[q] = fill;
    last = x;
  }
  const std::int16_t tail = last < 0 ? std::int16_t{0} : disparity[last];
  for (int q = last + 1; q < width; ++q) disparity[q] = tail;
}

}  // namespace

std::string ScanlineOptions::validate() const {
  if (!(occlusion_penalty >= 0) || !std::isfinite(occlusion_penalty))
    return "occlusion_penalty must be >= 0";
  if (!(match_reward >= 0) || !std::isfinite(match_reward)) return "match_reward must be >= 0";
  if (intensity_variation < 0 || intensity_variation > 255)
    return "intensity_variation must be in [0, 255]";
  return "";
}

void intensity_variations(const std::uint8_t* row, int width, int threshold, std::uint8_t* out) {
  for (int x = 0; x < width; ++x) {
    const int a = row[std::max(0, x - 1)], b = row[x], c = row[std::min(width - 1, x + 1)];
    out[x] = static_cast<std::uint8_t>(std::max({a, b, c}) - std::min({a, b, c}) >= threshold);
  }
}

void match_scanline(const std::uint16_t* cost, int width, int disparities, int window_area,
                    const std::uint8_t* left_row, const std::uint8_t* right_row,
                    const ScanlineOptions& options, ScanlineWorkspace& ws, std::int16_t* disparity,
                    std::uint8_t* matched) {
  const int d1 = disparities, w = width;
  const auto occ = static_cast<std::int32_t>(std::lround(options.occlusion_penalty * window_area));
  const auto reward = static_cast<std::int32_t>(std::lround(options.match_reward * window_area));
  const std::size_t cells = static_cast<std::size_t>(w) * d1;
  ws.m_prev.assign(d1, kInf);
  ws.m_prev2.assign(d1, kInf);
  ws.m_cur.assign(d1, kInf);
  ws.diag_prev.assign(d1, kInf);
  ws.diag_cur.assign(d1, kInf);
  ws.diag_src_prev.assign(d1, -1);
  ws.diag_src_cur.assign(d1, -1);
  ws.move.resize(cells);
  ws.right_src.resize(cells);
  ws.diag_src.resize(cells);
  ws.var_left.resize(w);
  ws.var_right.resize(w);
  intensity_variations(left_row, w, options.intensity_variation, ws.var_left.data());
  intensity_variations(right_row, w, options.intensity_variation, ws.var_right.data());

  std::int32_t best = kInf;
  int best_x = 0, best_d = 0;
  for (int x = 0; x < w; ++x) {
    const std::uint16_t* c = cost + static_cast<std::size_t>(x) * d1;
    std::uint8_t* mv = ws.move.data() + static_cast<std::size_t>(x) * d1;
    std::uint8_t* rsrc = ws.right_src.data() + static_cast<std::size_t>(x) * d1;
    std::int16_t* dsrc = ws.diag_src.data() + static_cast<std::size_t>(x) * d1;
    const int dmax = std::min(d1 - 1, x);  // x − d ≥ 0
    // Left occlusions: the running minimum of M along the diagonal ending at (x−2, d−1).
    ws.diag_cur[0] = kInf;
    ws.diag_src_cur[0] = -1;
    for (int d = 1; d < d1; ++d) {
      const std::int32_t from_m = ws.m_prev2[d - 1], from_run = ws.diag_prev[d - 1];
      const bool take_m = from_m <= from_run;
      ws.diag_cur[d] = take_m ? from_m : from_run;
      ws.diag_src_cur[d] = take_m ? static_cast<std::int16_t>(x - 2) : ws.diag_src_prev[d - 1];
    }
    // Right occlusions: suffix minimum over d' > d of M(x−1, d'), where the right image varies
    // at the last matched right pixel x−1−d'.
    std::int32_t suffix = kInf;
    int suffix_d = 0;
    const bool left_var = ws.var_left[x] != 0;
    const std::int32_t start_base = occ * (x > 0 ? 1 : 0);
    for (int d = d1 - 1; d >= 0; --d) {
      std::int32_t m = kInf;
      if (d <= dmax) {
        std::int32_t cand = start_base + (x - d > 0 ? occ : 0);
        std::uint8_t how = kStart;
        if (ws.m_prev[d] < cand) {
          cand = ws.m_prev[d];
          how = kMatch;
        }
        if (left_var && ws.diag_cur[d] + occ < cand) {
          cand = ws.diag_cur[d] + occ;
          how = kLeftOcclusion;
          dsrc[d] = ws.diag_src_cur[d];
        }
        if (suffix + occ < cand) {
          cand = suffix + occ;
          how = kRightOcclusion;
          rsrc[d] = static_cast<std::uint8_t>(suffix_d);
        }
        mv[d] = how;
        m = cand + c[d] - reward;
        const std::int32_t end = m + occ * ((x < w - 1 ? 1 : 0) + (x - d < w - 1 ? 1 : 0));
        if (end < best) {
          best = end;
          best_x = x;
          best_d = d;
        }
      }
      ws.m_cur[d] = m;
      // M(x−1, d) joins the suffix for the next smaller d.
      if (x >= 1 && d <= x - 1 && ws.var_right[x - 1 - d] && ws.m_prev[d] < suffix) {
        suffix = ws.m_prev[d];
        suffix_d = d;
      }
    }
    std::swap(ws.m_prev2, ws.m_prev);
    std::swap(ws.m_prev, ws.m_cur);
    std::swap(ws.diag_prev, ws.diag_cur);
    std::swap(ws.diag_src_prev, ws.diag_src_cur);
  }

  for (int q = 0; q < w; ++q) {
    matched[q] = 0;
    disparity[q] = 0;
  }
  int x = best_x, d = best_d;
  while (x >= 0) {
    disparity[x] = static_cast<std::int16_t>(d);
    matched[x] = 1;
    const std::size_t i = static_cast<std::size_t>(x) * d1 + d;
    const std::uint8_t how = ws.move[i];
    if (how == kStart) break;
    if (how == kMatch) {
      --x;
    } else if (how == kLeftOcclusion) {
      const int src = ws.diag_src[i];
      d -= x - 1 - src;
      x = src;
    } else {
      d = ws.right_src[i];
      --x;
    }
  }
  fill_occlusions(w, disparity, matched);
}

}  // namespace osr::stereo
