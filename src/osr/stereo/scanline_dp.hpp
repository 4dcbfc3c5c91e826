#pragma once
// Birchfield–Tomasi's dynamic-programming scanline matcher (ALGORITHMS.md §8.3): the match
// sequence of one row minimising γ = N_occ·κ_occ − N_m·κ_r + Σ d, pixels paired in order, each
// at most once, one κ_occ per run of occluded pixels (not per pixel), and an occlusion allowed
// only beside an intensity variation: a run occluded in the left scanline ends just left of a
// variation in the left image, one in the right scanline starts just right of a variation in
// the right image. O(W·D) per row: running minima along the diagonals and the columns of the
// (x, d) grid stand in for the per-occlusion-length search.

#include <cstdint>
#include <string>
#include <vector>

namespace osr::stereo {

struct ScanlineOptions {
  double occlusion_penalty = 25.0;  // κ_occ, grey levels per occlusion
  double match_reward = 5.0;        // κ_r, grey levels per match
  int intensity_variation = 5;      // grey levels: max − min over 3 pixels marking a variation
  std::string validate() const;
};

// Scratch memory of match_scanline, reused between rows of one thread (no allocation per row
// once it has grown to the widest row). M is held in 16 bits where a row's γ provably fits
// (twice the lanes per vector), else in 32.
struct ScanlineWorkspace {
  template <typename T>
  struct Grid {
    std::vector<T> m;  // M(x, d) of the whole row, [x·disparities + d]
    std::vector<T> infinite, diag_prev, diag_cur, gated, suffix;
    std::vector<T> right_gate;  // per reversed right pixel: lowest T where it varies, else ∞
  };
  Grid<std::int16_t> narrow;
  Grid<std::int32_t> wide;
  std::vector<std::int32_t> column_best;  // min over d of M(x, d)
  std::vector<std::uint8_t> var_left, var_right_reversed;
};

// True where the 3 pixels around x vary by at least `threshold` grey levels.
void intensity_variations(const std::uint8_t* row, int width, int threshold, std::uint8_t* out);

// Gives the unmatched pixels (matched[x] = 0) between matches the smaller disparity of the two
// (the background), those before the first match the first match's, those after the last the
// last one's; a row without matches gets 0.
void fill_occlusions(int width, std::int16_t* disparity, const std::uint8_t* matched);

// Matches one row. `cost` is [x·disparities + d] of the left view (the dissimilarity of left
// pixel x and right pixel x − d, summed over `window_area` pixels); disparities ≤ 256.
// Writes each left pixel's disparity to `disparity` and whether it was matched (1) or occluded
// (0) to `matched`. Occluded pixels get the smaller disparity of their matched neighbours (the
// background), the pixels before the first match the first match's. Options must be valid.
void match_scanline(const std::uint16_t* cost, int width, int disparities, int window_area,
                    const std::uint8_t* left_row, const std::uint8_t* right_row,
                    const ScanlineOptions& options, ScanlineWorkspace& ws, std::int16_t* disparity,
                    std::uint8_t* matched);

}  // namespace osr::stereo
