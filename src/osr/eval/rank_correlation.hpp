#pragma once
// Spearman's rank correlation, to measure how well the subspace score R orders positions as
// the brute-force NCC does (`osr bench detect`).

#include <vector>

namespace osr::eval {

// Spearman's rho of two equally long samples (average ranks for ties); 0 when either sample
// is constant or empty.
double rank_correlation(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace osr::eval
