// The scanline DP as first written (scalar, argmin pointers stored per cell): the reference
// that the vectorised match_scanline must reproduce exactly.

#include "scanline_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace osr::stereo::testing {
namespace {

struct ReferenceWorkspace {
  std::vector<std::int32_t> m_prev, m_prev2, m_cur, diag_prev, diag_cur;
  std::vector<std::int32_t> diag_src_prev, diag_src_cur, suffix, suffix_d;
  std::vector<std::uint8_t> move, right_src, var_left, var_right;
  std::vector<std::int16_t> diag_src;
};

constexpr std::int32_t kReferenceInf = std::numeric_limits<std::int32_t>::max() / 4;

enum ReferenceMove : std::uint8_t {
  kRefStart = 0,           // the sequence starts here
  kRefMatch = 1,           // from (x−1, d)
  kRefLeftOcclusion = 2,   // from (src, d − (x−1−src)): left pixels src+1 … x−1 unmatched
  kRefRightOcclusion = 3,  // from (x−1, d' > d): right pixels skipped
};

}  // namespace

void reference_match_scanline(const std::uint16_t* cost, int width, int disparities,
                              int window_area, const std::uint8_t* left_row,
                              const std::uint8_t* right_row, const ScanlineOptions& options,
                              std::int16_t* disparity, std::uint8_t* matched) {
  ReferenceWorkspace ws;
  const int d1 = disparities, w = width;
  const auto occ = static_cast<std::int32_t>(std::lround(options.occlusion_penalty * window_area));
  const auto reward = static_cast<std::int32_t>(std::lround(options.match_reward * window_area));
  const std::size_t cells = static_cast<std::size_t>(w) * d1;
  ws.m_prev.assign(d1, kReferenceInf);
  ws.m_prev2.assign(d1, kReferenceInf);
  ws.m_cur.assign(d1, kReferenceInf);
  ws.diag_prev.assign(d1, kReferenceInf);
  ws.diag_cur.assign(d1, kReferenceInf);
  ws.diag_src_prev.assign(d1, -1);
  ws.diag_src_cur.assign(d1, -1);
  ws.move.resize(cells);
  ws.right_src.resize(cells);
  ws.diag_src.resize(cells);
  ws.var_left.resize(w);
  ws.var_right.resize(w);
  intensity_variations(left_row, w, options.intensity_variation, ws.var_left.data());
  intensity_variations(right_row, w, options.intensity_variation, ws.var_right.data());

  std::int32_t best = kReferenceInf;
  int best_x = 0, best_d = 0;
  std::vector<std::int32_t>& suffix = ws.suffix;
  std::vector<std::int32_t>& suffix_d = ws.suffix_d;
  suffix.resize(d1);
  suffix_d.resize(d1);
  for (int x = 0; x < w; ++x) {
    // Distinct arrays: __restrict lets the compiler keep values in registers and vectorise.
    const std::uint16_t* __restrict c = cost + static_cast<std::size_t>(x) * d1;
    std::uint8_t* __restrict mv = ws.move.data() + static_cast<std::size_t>(x) * d1;
    std::uint8_t* __restrict rsrc = ws.right_src.data() + static_cast<std::size_t>(x) * d1;
    std::int16_t* __restrict dsrc = ws.diag_src.data() + static_cast<std::size_t>(x) * d1;
    const int dmax = std::min(d1 - 1, x);  // x − d ≥ 0
    const std::int32_t* __restrict mp = ws.m_prev.data();
    const std::int32_t* __restrict mp2 = ws.m_prev2.data();
    const std::int32_t* __restrict dp = ws.diag_prev.data();
    const std::int32_t* __restrict dsp = ws.diag_src_prev.data();
    std::int32_t* __restrict dc = ws.diag_cur.data();
    std::int32_t* __restrict dsc = ws.diag_src_cur.data();
    std::int32_t* __restrict mc = ws.m_cur.data();
    const std::int32_t* __restrict sfx = suffix.data();
    const std::int32_t* __restrict sfx_d = suffix_d.data();
    // Left occlusions: the running minimum of M along the diagonal ending at (x−2, d−1).
    dc[0] = kReferenceInf;
    dsc[0] = -1;
    for (int d = 1; d < d1; ++d) {
      const bool take_m = mp2[d - 1] <= dp[d - 1];
      dc[d] = take_m ? mp2[d - 1] : dp[d - 1];
      dsc[d] = take_m ? x - 2 : dsp[d - 1];
    }
    // Right occlusions: suffix minimum over d' > d of M(x−1, d'), where the right image varies
    // at the last matched right pixel x−1−d'.
    std::int32_t run = kReferenceInf, run_d = 0;
    for (int d = d1 - 1; d >= 0; --d) {
      suffix[d] = run;
      suffix_d[d] = run_d;
      const bool joins = d <= x - 1 && ws.var_right[std::max(0, x - 1 - d)] && mp[d] < run;
      run = joins ? mp[d] : run;
      run_d = joins ? d : run_d;
    }
    const std::int32_t left_gate = ws.var_left[x] ? 0 : kReferenceInf;
    const std::int32_t start_x = occ * (x > 0 ? 1 : 0);
    std::int32_t column_best = kReferenceInf;
    int column_best_d = 0;
    for (int d = 0; d <= dmax; ++d) {
      std::int32_t cand = start_x + (x - d > 0 ? occ : 0);
      std::uint8_t how = kRefStart;
      const bool match = mp[d] < cand;
      cand = match ? mp[d] : cand;
      how = match ? std::uint8_t{kRefMatch} : how;
      const std::int32_t left_occ = dc[d] + occ + left_gate;
      const bool left = left_occ < cand;
      cand = left ? left_occ : cand;
      how = left ? std::uint8_t{kRefLeftOcclusion} : how;
      const std::int32_t right_occ = sfx[d] + occ;
      const bool right = right_occ < cand;
      cand = right ? right_occ : cand;
      how = right ? std::uint8_t{kRefRightOcclusion} : how;
      mv[d] = how;
      dsrc[d] = static_cast<std::int16_t>(dsc[d]);
      rsrc[d] = static_cast<std::uint8_t>(sfx_d[d]);
      mc[d] = cand + c[d] - reward;
    }
    for (int d = dmax + 1; d < d1; ++d) mc[d] = kReferenceInf;
    for (int d = 0; d <= dmax; ++d) column_best = std::min(column_best, mc[d]);
    while (mc[column_best_d] != column_best) ++column_best_d;
    // Ending here leaves left pixels x+1 … (one run) and right pixels x−d+1 … (another).
    if (x < w - 1) {
      if (column_best + 2 * occ < best) {
        best = column_best + 2 * occ;
        best_x = x;
        best_d = column_best_d;
      }
    } else {
      for (int d = 0; d <= dmax; ++d)
        if (mc[d] + (d > 0 ? occ : 0) < best) {
          best = mc[d] + (d > 0 ? occ : 0);
          best_x = x;
          best_d = d;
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
    if (how == kRefStart) break;
    if (how == kRefMatch) {
      --x;
    } else if (how == kRefLeftOcclusion) {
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

}  // namespace osr::stereo::testing
