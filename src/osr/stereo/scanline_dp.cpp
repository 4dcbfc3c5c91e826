#include "osr/stereo/scanline_dp.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "osr/stereo/detail/vector_clones.hpp"

namespace osr::stereo {
namespace {

constexpr std::int32_t kInf = std::numeric_limits<std::int32_t>::max() / 4;

// out[d] = M(x−1, d) where the right image varies at its right pixel, else ∞.
inline void gate_by_variation(const std::uint8_t* __restrict varies,
                              const std::int32_t* __restrict m, int n,
                              std::int32_t* __restrict out) {
  for (int d = 0; d < n; ++d) out[d] = varies[d] ? m[d] : kInf;
}

#if defined(__GNUC__) && !defined(__clang__)
// Eight disparities in one vector register (GCC's vector extension; without AVX2 it is lowered
// to SSE2 pairs).
using Lanes = std::int32_t __attribute__((vector_size(32)));
#endif

// out[d] = min over d' ≥ d of in[d'] for d < n, where `in` holds ∞ from n up to the next
// multiple of 8. A serial running minimum is one dependent min per disparity; eight lanes
// take three shifted mins within a vector and one carried across vectors.
inline void suffix_minimum(const std::int32_t* in, int n, std::int32_t* out) {
#if defined(__GNUC__) && !defined(__clang__)
  const Lanes inf = Lanes{} + kInf;
  Lanes carry = inf;
  for (int b = (n + 7) / 8 * 8 - 8; b >= 0; b -= 8) {
    Lanes v;
    std::memcpy(&v, in + b, sizeof v);
    Lanes t = __builtin_shuffle(v, inf, Lanes{1, 2, 3, 4, 5, 6, 7, 8});
    v = v < t ? v : t;
    t = __builtin_shuffle(v, inf, Lanes{2, 3, 4, 5, 6, 7, 8, 9});
    v = v < t ? v : t;
    t = __builtin_shuffle(v, inf, Lanes{4, 5, 6, 7, 8, 9, 10, 11});
    v = v < t ? v : t;
    v = v < carry ? v : carry;
    std::memcpy(out + b, &v, sizeof v);
    carry = Lanes{} + v[0];
  }
#else
  std::int32_t run = kInf;
  for (int d = n - 1; d >= 0; --d) out[d] = run = std::min(run, in[d]);
#endif
}

struct RowEnd {
  int x = 0, d = 0;
};

// The forward pass: M(x, d), the least γ of a sequence whose last match is left pixel x with
// right pixel x − d, for every cell. Only the minima are kept (no moves, no argmin pointers):
// the trace-back finds the few predecessors it needs again from M, so every loop below is a
// plain loop over d that the compiler vectorises.
OSR_STEREO_VECTOR_CLONES RowEnd forward_pass(const std::uint16_t* __restrict cost, int w, int d1,
                                             std::int32_t occ, std::int32_t reward,
                                             ScanlineWorkspace& ws) {
  std::int32_t* __restrict m = ws.m.data();
  const std::int32_t* __restrict inf = ws.infinite.data();
  const std::uint8_t* __restrict var_left = ws.var_left.data();
  const std::uint8_t* __restrict var_right_rev = ws.var_right_reversed.data();
  std::int32_t* __restrict gated = ws.gated.data();
  std::int32_t* __restrict suffix = ws.suffix.data();
  std::int32_t best = kInf;
  RowEnd end;
  for (int x = 0; x < w; ++x) {
    const std::uint16_t* __restrict c = cost + static_cast<std::size_t>(x) * d1;
    std::int32_t* __restrict mc = m + static_cast<std::size_t>(x) * d1;
    const std::int32_t* __restrict mp = x >= 1 ? mc - d1 : inf;
    const std::int32_t* __restrict mp2 = x >= 2 ? mc - 2 * d1 : inf;
    const std::int32_t* __restrict dp = ws.diag_prev.data();
    std::int32_t* __restrict dc = ws.diag_cur.data();
    const int dmax = std::min(d1 - 1, x);  // x − d ≥ 0
    // Left occlusions: the running minimum of M along the diagonal ending at (x−2, d−1).
    dc[0] = kInf;
    for (int d = 1; d < d1; ++d) dc[d] = std::min(mp2[d - 1], dp[d - 1]);
    // Right occlusions: the minimum over d' > d of M(x−1, d') where the right image varies at
    // the last matched right pixel x−1−d' (var_right_rev[w−x+d'] = var_right[x−1−d'], 0 past
    // the image's left edge, where M(x−1, d') is infinite anyway).
    const std::uint8_t* __restrict vr = var_right_rev + (w - x);
    gate_by_variation(vr, mp, d1, gated);
    suffix_minimum(gated, d1, suffix);
    const std::int32_t* __restrict after = suffix + 1;  // right occlusions need d' > d
    const std::int32_t left_gate = var_left[x] ? 0 : kInf;
    const std::int32_t start_x = occ * (x > 0 ? 1 : 0);
    // The best predecessor: a start (occluding what lies before), a match, or an occlusion.
    for (int d = 0; d <= dmax; ++d) {
      std::int32_t best_in = std::min(start_x + (x - d > 0 ? occ : 0), mp[d]);
      best_in = std::min(best_in, dc[d] + occ + left_gate);
      best_in = std::min(best_in, after[d] + occ);
      mc[d] = best_in + c[d] - reward;
    }
    for (int d = dmax + 1; d < d1; ++d) mc[d] = kInf;
    std::swap(ws.diag_prev, ws.diag_cur);
    // Ending here leaves left pixels x+1 … (one run) and right pixels x−d+1 … (another).
    if (x < w - 1) {
      std::int32_t column_best = kInf;
      for (int d = 0; d <= dmax; ++d) column_best = std::min(column_best, mc[d]);
      if (column_best + 2 * occ < best) {
        best = column_best + 2 * occ;
        end.x = x;
        end.d = static_cast<int>(std::find(mc, mc + dmax + 1, column_best) - mc);
      }
    } else {
      for (int d = 0; d <= dmax; ++d)
        if (mc[d] + (d > 0 ? occ : 0) < best) {
          best = mc[d] + (d > 0 ? occ : 0);
          end.x = x;
          end.d = d;
        }
    }
  }
  return end;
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

void match_scanline(const std::uint16_t* cost, int width, int disparities, int window_area,
                    const std::uint8_t* left_row, const std::uint8_t* right_row,
                    const ScanlineOptions& options, ScanlineWorkspace& ws, std::int16_t* disparity,
                    std::uint8_t* matched) {
  const int d1 = disparities, w = width;
  const auto occ = static_cast<std::int32_t>(std::lround(options.occlusion_penalty * window_area));
  const auto reward = static_cast<std::int32_t>(std::lround(options.match_reward * window_area));
  const std::size_t cells = static_cast<std::size_t>(w) * d1;
  if (ws.m.size() < cells) ws.m.resize(cells);
  ws.infinite.assign(d1, kInf);
  ws.diag_prev.assign(d1, kInf);
  ws.diag_cur.assign(d1, kInf);
  // ∞ beyond d1: the suffix minimum reads whole vectors of 8, the forward pass suffix[d1].
  ws.gated.assign(static_cast<std::size_t>(d1) + 8, kInf);
  ws.suffix.assign(static_cast<std::size_t>(d1) + 8, kInf);
  ws.var_left.resize(w);
  intensity_variations(left_row, w, options.intensity_variation, ws.var_left.data());
  ws.var_right_reversed.assign(static_cast<std::size_t>(w) + d1, 0);
  intensity_variations(right_row, w, options.intensity_variation, ws.var_right_reversed.data());
  std::reverse(ws.var_right_reversed.begin(), ws.var_right_reversed.begin() + w);
  const RowEnd end = forward_pass(cost, w, d1, occ, reward, ws);

  // Trace-back. Which predecessor a cell took is found again from M: the first of start,
  // match, left occlusion, right occlusion (the forward pass's order on ties) whose γ equals
  // the cell's. A left occlusion's source is the latest cell on its diagonal holding the
  // diagonal's minimum, a right occlusion's the largest d' holding its minimum.
  const std::int32_t* m = ws.m.data();
  auto at = [&](int x, int d) { return m[static_cast<std::size_t>(x) * d1 + d]; };
  std::fill(matched, matched + w, std::uint8_t{0});
  std::fill(disparity, disparity + w, std::int16_t{0});
  int x = end.x, d = end.d;
  while (x >= 0) {
    disparity[x] = static_cast<std::int16_t>(d);
    matched[x] = 1;
    const std::size_t i = static_cast<std::size_t>(x) * d1 + d;
    const std::int32_t reached = m[i] - cost[i] + reward;                 // γ before this match
    if (reached == occ * (x > 0 ? 1 : 0) + (x - d > 0 ? occ : 0)) break;  // start
    if (x >= 1 && at(x - 1, d) == reached) {
      --x;
      continue;
    }
    if (ws.var_left[x] && x >= 2 && d >= 1) {
      int best_k = 1;
      for (int k = 2; k <= d && x - 1 - k >= 0; ++k)
        if (at(x - 1 - k, d - k) < at(x - 1 - best_k, d - best_k)) best_k = k;
      if (at(x - 1 - best_k, d - best_k) + occ == reached) {
        x -= 1 + best_k;
        d -= best_k;
        continue;
      }
    }
    int best_d = d1 - 1;
    const std::uint8_t* vr = ws.var_right_reversed.data() + (w - x);
    auto gated = [&](int dd) { return vr[dd] ? at(x - 1, dd) : kInf; };
    for (int dd = d1 - 2; dd > d; --dd)
      if (gated(dd) < gated(best_d)) best_d = dd;
    d = best_d;
    --x;
  }
  fill_occlusions(w, disparity, matched);
}

}  // namespace osr::stereo
