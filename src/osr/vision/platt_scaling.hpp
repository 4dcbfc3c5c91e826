#pragma once
// Platt scaling (Platt 1999, with the Newton iteration of Lin, Lin and Weng 2007): a logistic
// P(litter | f) = 1 / (1 + exp(a·f + b)) fitted to a classifier's decision values f and the
// true labels, so that an SVM's margin becomes a confidence in [0, 1] comparable with a
// forest's vote share.

#include <vector>

namespace osr::vision {

struct PlattScaling {
  double a = -1, b = 0;
  double probability(double decision) const;  // in [0, 1]
};

// Fits a and b by maximum likelihood on Platt's smoothed targets. OSR_CHECK: as many labels
// (true = positive) as values, and both classes present.
PlattScaling fit_platt_scaling(const std::vector<double>& decisions,
                               const std::vector<bool>& positive);

}  // namespace osr::vision
