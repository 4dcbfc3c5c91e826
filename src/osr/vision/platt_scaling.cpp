#include "osr/vision/platt_scaling.hpp"

#include <algorithm>
#include <cmath>

#include "osr/core/error.hpp"

namespace osr::vision {

double PlattScaling::probability(double decision) const {
  // Written so that exp never overflows.
  const double z = a * decision + b;
  return z >= 0 ? std::exp(-z) / (1 + std::exp(-z)) : 1 / (1 + std::exp(z));
}

PlattScaling fit_platt_scaling(const std::vector<double>& f, const std::vector<bool>& positive) {
  OSR_CHECK(f.size() == positive.size(), "fit_platt_scaling: one label per decision value");
  const auto n_pos = static_cast<double>(std::count(positive.begin(), positive.end(), true));
  const double n_neg = static_cast<double>(f.size()) - n_pos;
  OSR_CHECK(n_pos > 0 && n_neg > 0, "fit_platt_scaling: needs positives and negatives");
  // Smoothed targets keep the fit finite when the classes are separable.
  const double hi = (n_pos + 1) / (n_pos + 2), lo = 1 / (n_neg + 2);
  std::vector<double> t(f.size());
  for (size_t i = 0; i < f.size(); ++i) t[i] = positive[i] ? hi : lo;
  auto loss = [&](double a, double b) {  // the negative log likelihood, overflow-free
    double sum = 0;
    for (size_t i = 0; i < f.size(); ++i) {
      const double z = a * f[i] + b;
      sum +=
          z >= 0 ? t[i] * z + std::log1p(std::exp(-z)) : (t[i] - 1) * z + std::log1p(std::exp(z));
    }
    return sum;
  };
  PlattScaling p{0, std::log((n_neg + 1) / (n_pos + 1))};
  double value = loss(p.a, p.b);
  for (int iteration = 0; iteration < 100; ++iteration) {
    // Gradient and Hessian (with a small ridge) of the loss in (a, b).
    double h11 = 1e-12, h22 = 1e-12, h21 = 0, g1 = 0, g2 = 0;
    for (size_t i = 0; i < f.size(); ++i) {
      const double q = p.probability(f[i]);  // the model's P(positive)
      const double d1 = t[i] - q, d2 = q * (1 - q);
      h11 += f[i] * f[i] * d2;
      h22 += d2;
      h21 += f[i] * d2;
      g1 += f[i] * d1;
      g2 += d1;
    }
    if (std::abs(g1) < 1e-5 && std::abs(g2) < 1e-5) break;
    const double det = h11 * h22 - h21 * h21;
    const double da = -(h22 * g1 - h21 * g2) / det, db = -(-h21 * g1 + h11 * g2) / det;
    const double slope = g1 * da + g2 * db;
    double step = 1;  // backtracking line search
    while (step >= 1e-10) {
      const double a = p.a + step * da, b = p.b + step * db;
      const double v = loss(a, b);
      if (v < value + 1e-4 * step * slope) {
        p = {a, b};
        value = v;
        break;
      }
      step /= 2;
    }
    if (step < 1e-10) break;
  }
  return p;
}

}  // namespace osr::vision
