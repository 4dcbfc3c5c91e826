#include "osr/stereo/scanline_dp.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "osr/stereo/detail/vector_clones.hpp"

namespace osr::stereo {
namespace {

// ∞ of the 32-bit grid; the 16-bit one's depends on κ_occ (see match_scanline).
constexpr std::int32_t kInf = std::numeric_limits<std::int32_t>::max() / 4;

// out[d] = M(x−1, d) where the right image varies at its right pixel, else ∞: `gate` is the
// lowest T there and ∞ elsewhere (M ≤ ∞), so a max, which vectorises in any width.
template <typename T>
inline void gate_by_variation(const T* __restrict gate, const T* __restrict m, int n,
                              T* __restrict out) {
  for (int d = 0; d < n; ++d) out[d] = std::max(m[d], gate[d]);
}

// out[d] = min over d' ≥ d of in[d'] for d < n, where `in` holds ∞ from n up to the next
// multiple of the lanes (16 of T). A serial running minimum is one dependent min per disparity;
// a vector of lanes takes log2(lanes) shifted mins within it and one carried across vectors.
#if defined(__GNUC__) && !defined(__clang__)
// GCC's vector extension, 32 bytes (without AVX2 it is lowered to SSE2 pairs).
using Lanes32 = std::int32_t __attribute__((vector_size(32)));
using Lanes16 = std::int16_t __attribute__((vector_size(32)));

inline void suffix_minimum(const std::int32_t* in, int n, std::int32_t inf, std::int32_t* out) {
  const Lanes32 infs = Lanes32{} + inf;
  Lanes32 carry = infs;
  for (int b = (n + 7) / 8 * 8 - 8; b >= 0; b -= 8) {
    Lanes32 v;
    std::memcpy(&v, in + b, sizeof v);
    Lanes32 t = __builtin_shuffle(v, infs, Lanes32{1, 2, 3, 4, 5, 6, 7, 8});
    v = v < t ? v : t;
    t = __builtin_shuffle(v, infs, Lanes32{2, 3, 4, 5, 6, 7, 8, 9});
    v = v < t ? v : t;
    t = __builtin_shuffle(v, infs, Lanes32{4, 5, 6, 7, 8, 9, 10, 11});
    v = v < t ? v : t;
    v = v < carry ? v : carry;
    std::memcpy(out + b, &v, sizeof v);
    carry = Lanes32{} + v[0];
  }
}

inline void suffix_minimum(const std::int16_t* in, int n, std::int16_t inf, std::int16_t* out) {
  const Lanes16 infs = Lanes16{} + inf;
  Lanes16 carry = infs;
  for (int b = (n + 15) / 16 * 16 - 16; b >= 0; b -= 16) {
    Lanes16 v;
    std::memcpy(&v, in + b, sizeof v);
    Lanes16 t =
        __builtin_shuffle(v, infs, Lanes16{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
    v = v < t ? v : t;
    t = __builtin_shuffle(v, infs, Lanes16{2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17});
    v = v < t ? v : t;
    t = __builtin_shuffle(v, infs,
                          Lanes16{4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19});
    v = v < t ? v : t;
    t = __builtin_shuffle(v, infs,
                          Lanes16{8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23});
    v = v < t ? v : t;
    v = v < carry ? v : carry;
    std::memcpy(out + b, &v, sizeof v);
    carry = Lanes16{} + v[0];
  }
}
#else
template <typename T>
inline void suffix_minimum(const T* in, int n, T inf, T* out) {
  T run = inf;
  for (int d = n - 1; d >= 0; --d) out[d] = run = std::min(run, in[d]);
}
#endif

// The forward pass: M(x, d), the least γ of a sequence whose last match is left pixel x with
// right pixel x − d, for every cell, and each column's minimum. Only the minima are kept (no
// moves, no argmin pointers): the trace-back finds the few predecessors it needs again from M,
// so every loop below is a plain loop over d that the compiler vectorises. T must hold every γ
// and inf + occ (match_scanline checks); sums stay below inf + occ, so nothing overflows.
template <typename T>
[[gnu::always_inline]] inline void forward_pass(const std::uint16_t* __restrict cost, int w, int d1,
                                                T occ, T reward, T inf,
                                                const std::uint8_t* __restrict var_left,
                                                ScanlineWorkspace::Grid<T>& g,
                                                std::int32_t* __restrict column_best) {
  T* __restrict m = g.m.data();
  T* __restrict gated = g.gated.data();
  T* __restrict suffix = g.suffix.data();
  for (int x = 0; x < w; ++x) {
    const std::uint16_t* __restrict c = cost + static_cast<std::size_t>(x) * d1;
    T* __restrict mc = m + static_cast<std::size_t>(x) * d1;
    const T* __restrict mp = x >= 1 ? mc - d1 : g.infinite.data();
    const T* __restrict mp2 = x >= 2 ? mc - 2 * d1 : g.infinite.data();
    const T* __restrict dp = g.diag_prev.data();
    T* __restrict dc = g.diag_cur.data();
    const int dmax = std::min(d1 - 1, x);  // x − d ≥ 0
    // Left occlusions: the running minimum of M along the diagonal ending at (x−2, d−1); only
    // where the left image varies at x.
    dc[0] = inf;
    for (int d = 1; d < d1; ++d) dc[d] = std::min(mp2[d - 1], dp[d - 1]);
    const T* __restrict left_src = var_left[x] ? dc : g.infinite.data();
    // Right occlusions: the minimum over d' > d of M(x−1, d') where the right image varies at
    // the last matched right pixel x−1−d' (right_gate[w−x+d'] for var_right[x−1−d'], ∞ past
    // the image's left edge, where M(x−1, d') is infinite anyway).
    gate_by_variation(g.right_gate.data() + (w - x), mp, d1, gated);
    suffix_minimum(gated, d1, inf, suffix);
    const T* __restrict after = suffix + 1;  // right occlusions need d' > d
    const T start_x = static_cast<T>(x > 0 ? occ : 0);
    const T start_edge = static_cast<T>(start_x + occ);
    // The best predecessor: a start (occluding what lies before), a match, or an occlusion.
    // (x − d > 0 holds for every d < x; the last cell of the first columns has d = x.)
    auto cell = [&](int d, T start) {
      T best_in = std::min(start, mp[d]);
      best_in = std::min(best_in, static_cast<T>(left_src[d] + occ));
      best_in = std::min(best_in, static_cast<T>(after[d] + occ));
      return static_cast<T>(best_in + static_cast<T>(c[d]) - reward);
    };
    T column = inf;
    for (int d = 0; d < dmax; ++d) {
      const T v = cell(d, start_edge);
      mc[d] = v;
      column = std::min(column, v);
    }
    mc[dmax] = cell(dmax, dmax == x ? start_x : start_edge);
    column = std::min(column, mc[dmax]);
    for (int d = dmax + 1; d < d1; ++d) mc[d] = inf;
    column_best[x] = column;
    std::swap(g.diag_prev, g.diag_cur);
  }
}

OSR_STEREO_VECTOR_CLONES void forward_pass_narrow(const std::uint16_t* cost, int w, int d1,
                                                  std::int16_t occ, std::int16_t reward,
                                                  std::int16_t inf, ScanlineWorkspace& ws) {
  forward_pass<std::int16_t>(cost, w, d1, occ, reward, inf, ws.var_left.data(), ws.narrow,
                             ws.column_best.data());
}

OSR_STEREO_VECTOR_CLONES void forward_pass_wide(const std::uint16_t* cost, int w, int d1,
                                                std::int32_t occ, std::int32_t reward,
                                                ScanlineWorkspace& ws) {
  forward_pass<std::int32_t>(cost, w, d1, occ, reward, kInf, ws.var_left.data(), ws.wide,
                             ws.column_best.data());
}

template <typename T>
void reset_grid(ScanlineWorkspace::Grid<T>& g, const std::vector<std::uint8_t>& var_right_reversed,
                int w, int d1, T inf) {
  const std::size_t cells = static_cast<std::size_t>(w) * d1;
  if (g.m.size() < cells) g.m.resize(cells);
  g.infinite.assign(d1, inf);
  g.diag_prev.assign(d1, inf);
  g.diag_cur.assign(d1, inf);
  // ∞ beyond d1: the suffix minimum reads whole vectors, the forward pass suffix[d1].
  g.gated.assign(static_cast<std::size_t>(d1) + 16, inf);
  g.suffix.assign(static_cast<std::size_t>(d1) + 16, inf);
  g.right_gate.resize(var_right_reversed.size());
  for (std::size_t i = 0; i < var_right_reversed.size(); ++i)
    g.right_gate[i] = var_right_reversed[i] ? std::numeric_limits<T>::lowest() : inf;
}

// The largest entry of a row's costs.
OSR_STEREO_VECTOR_CLONES std::uint16_t largest_cost(const std::uint16_t* __restrict cost,
                                                    std::size_t n) {
  std::uint16_t top = 0;
  for (std::size_t i = 0; i < n; ++i) top = std::max(top, cost[i]);
  return top;
}

struct RowEnd {
  int x = 0, d = 0;
};

// Where the best sequence ends: ending at (x, d) leaves left pixels x+1 … (one occluded run)
// and right pixels x−d+1 … (another); in the last column only the right run is left, when
// d > 0. The first strictly best, in the order x, then d.
template <typename T>
RowEnd best_end(const T* m, const std::int32_t* column_best, int w, int d1, std::int32_t occ) {
  std::int64_t best = std::numeric_limits<std::int64_t>::max();
  RowEnd end;
  for (int x = 0; x + 1 < w; ++x)
    if (column_best[x] + 2 * static_cast<std::int64_t>(occ) < best) {
      best = column_best[x] + 2 * static_cast<std::int64_t>(occ);
      end.x = x;
    }
  const T* col = m + static_cast<std::size_t>(end.x) * d1;
  end.d = static_cast<int>(std::find(col, col + d1, static_cast<T>(column_best[end.x])) - col);
  const T* last = m + static_cast<std::size_t>(w - 1) * d1;
  for (int d = 0; d <= std::min(d1 - 1, w - 1); ++d)
    if (last[d] + static_cast<std::int64_t>(d > 0 ? occ : 0) < best) {
      best = last[d] + static_cast<std::int64_t>(d > 0 ? occ : 0);
      end.x = w - 1;
      end.d = d;
    }
  return end;
}

// Trace-back. Which predecessor a cell took is found again from M: the first of start, match,
// left occlusion, right occlusion (the forward pass's order on ties) whose γ equals the
// cell's. A left occlusion's source is the latest cell on its diagonal holding the diagonal's
// minimum, a right occlusion's the largest d' holding its minimum.
template <typename T>
void trace_back(const T* m, const std::uint16_t* cost, int w, int d1, std::int32_t occ,
                std::int32_t reward, T inf, const ScanlineWorkspace& ws, RowEnd end,
                std::int16_t* disparity, std::uint8_t* matched) {
  auto at = [&](int x, int d) -> std::int32_t { return m[static_cast<std::size_t>(x) * d1 + d]; };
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
    auto gated = [&](int dd) -> std::int32_t { return vr[dd] ? at(x - 1, dd) : inf; };
    for (int dd = d1 - 2; dd > d; --dd)
      if (gated(dd) < gated(best_d)) best_d = dd;
    d = best_d;
    --x;
  }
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
  auto varies = [threshold](int a, int b, int c) {
    return static_cast<std::uint8_t>(std::max(a, std::max(b, c)) - std::min(a, std::min(b, c)) >=
                                     threshold);
  };
  if (width == 1) {
    out[0] = varies(row[0], row[0], row[0]);
    return;
  }
  out[0] = varies(row[0], row[0], row[1]);  // the ends repeat themselves outside the row
  for (int x = 1; x + 1 < width; ++x) out[x] = varies(row[x - 1], row[x], row[x + 1]);
  out[width - 1] = varies(row[width - 2], row[width - 1], row[width - 1]);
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
  ws.column_best.resize(w);
  ws.var_left.resize(w);
  intensity_variations(left_row, w, options.intensity_variation, ws.var_left.data());
  ws.var_right_reversed.assign(static_cast<std::size_t>(w) + d1, 0);
  intensity_variations(right_row, w, options.intensity_variation, ws.var_right_reversed.data());
  std::reverse(ws.var_right_reversed.begin(), ws.var_right_reversed.begin() + w);
  // Every γ lies in [−κ_r·w, 2κ_occ + max cost − κ_r] (a start is always open, each match
  // earns at most κ_r); 16 bits hold them with ∞ = 32767 − κ_occ above, so ∞ + κ_occ fits too.
  const std::int64_t top = 2 * static_cast<std::int64_t>(occ) +
                           largest_cost(cost, static_cast<std::size_t>(w) * d1) - reward;
  const std::int64_t inf16 =
      std::numeric_limits<std::int16_t>::max() - static_cast<std::int64_t>(occ);
  const bool narrow = top < inf16 && static_cast<std::int64_t>(reward) * w <= 32768;
  if (narrow) {
    const auto inf = static_cast<std::int16_t>(inf16);
    reset_grid(ws.narrow, ws.var_right_reversed, w, d1, inf);
    forward_pass_narrow(cost, w, d1, static_cast<std::int16_t>(occ),
                        static_cast<std::int16_t>(reward), inf, ws);
    const RowEnd end = best_end(ws.narrow.m.data(), ws.column_best.data(), w, d1, occ);
    trace_back(ws.narrow.m.data(), cost, w, d1, occ, reward, inf, ws, end, disparity, matched);
  } else {
    reset_grid(ws.wide, ws.var_right_reversed, w, d1, kInf);
    forward_pass_wide(cost, w, d1, occ, reward, ws);
    const RowEnd end = best_end(ws.wide.m.data(), ws.column_best.data(), w, d1, occ);
    trace_back(ws.wide.m.data(), cost, w, d1, occ, reward, kInf, ws, end, disparity, matched);
  }
  fill_occlusions(w, disparity, matched);
}

}  // namespace osr::stereo
