#include "osr/vision/box_refiner.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "osr/core/error.hpp"

namespace osr::vision {

std::string BoxRefinerOptions::validate() const {
  if (!(ridge > 0)) return "ridge must be > 0";
  if (!(max_offset > 0)) return "max_offset must be > 0";
  return {};
}

std::array<double, 4> box_offsets(const cv::Rect2d& p, const cv::Rect2d& g) {
  return {(g.x + g.width / 2 - (p.x + p.width / 2)) / p.width,
          (g.y + g.height / 2 - (p.y + p.height / 2)) / p.height, std::log(g.width / p.width),
          std::log(g.height / p.height)};
}

cv::Rect2d apply_offsets(const cv::Rect2d& p, const std::array<double, 4>& t) {
  const double cx = p.x + p.width / 2 + t[0] * p.width;
  const double cy = p.y + p.height / 2 + t[1] * p.height;
  const double w = p.width * std::exp(t[2]), h = p.height * std::exp(t[3]);
  return {cx - w / 2, cy - h / 2, w, h};
}

cv::Rect2d randomly_moved(const cv::Rect2d& b, std::mt19937_64& rng, double max_shift,
                          double max_stretch) {
  std::uniform_real_distribution<double> shift(-max_shift, max_shift),
      stretch(-max_stretch, max_stretch);
  const double w = b.width * std::exp(stretch(rng));
  const double h = b.height * std::exp(stretch(rng));
  const double cx = b.x + b.width / 2 + shift(rng) * w;
  const double cy = b.y + b.height / 2 + shift(rng) * h;
  return {cx - w / 2, cy - h / 2, w, h};
}

BoxRefiner BoxRefiner::train(const cv::Mat& features, const std::vector<cv::Rect2d>& boxes,
                             const std::vector<cv::Rect2d>& truths, const BoxRefinerOptions& o) {
  require_valid(o, "BoxRefiner::train");
  OSR_CHECK(features.type() == CV_32F && features.rows == static_cast<int>(boxes.size()) &&
                boxes.size() == truths.size() && features.rows >= 2,
            "BoxRefiner::train: one feature row and one true box per box, at least 2");
  auto sized = [](const cv::Rect2d& b) { return b.width > 0 && b.height > 0; };
  OSR_CHECK(std::all_of(boxes.begin(), boxes.end(), sized) &&
                std::all_of(truths.begin(), truths.end(), sized),
            "BoxRefiner::train: every box and true box must have a positive size");
  const int n = features.rows, f = features.cols;
  Eigen::MatrixXd x(n, f);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < f; ++k) x(i, k) = features.at<float>(i, k);
  Eigen::MatrixXd y(n, 4);
  for (int i = 0; i < n; ++i) {
    const auto t = box_offsets(boxes[static_cast<size_t>(i)], truths[static_cast<size_t>(i)]);
    for (int k = 0; k < 4; ++k) y(i, k) = t[static_cast<size_t>(k)];
  }
  // Standardise the features so that one λ suits HOG bins and colour cues alike; a constant
  // feature keeps unit scale (its weight is then shrunk to nothing by the ridge).
  const Eigen::RowVectorXd mean = x.colwise().mean();
  x.rowwise() -= mean;
  Eigen::RowVectorXd scale = (x.colwise().squaredNorm() / n).cwiseSqrt();
  for (int k = 0; k < f; ++k)
    if (!(scale(k) > 1e-9)) scale(k) = 1;
  x = x.array().rowwise() / scale.array();
  const Eigen::RowVectorXd y_mean = y.colwise().mean();
  y.rowwise() -= y_mean;
  Eigen::MatrixXd gram = x.transpose() * x;
  gram.diagonal().array() += o.ridge * n;
  const Eigen::MatrixXd w = gram.ldlt().solve(x.transpose() * y);  // f × 4, standardised
  BoxRefiner r;
  r.options_ = o;
  r.feature_length_ = f;
  r.weights_.resize(static_cast<size_t>(4 * (f + 1)));
  for (int k = 0; k < 4; ++k) {
    double bias = y_mean(k);
    for (int j = 0; j < f; ++j) {
      const double wj = w(j, k) / scale(j);  // back to raw features
      r.weights_[static_cast<size_t>(k * (f + 1) + j)] = static_cast<float>(wj);
      bias -= wj * mean(j);
    }
    r.weights_[static_cast<size_t>(k * (f + 1) + f)] = static_cast<float>(bias);
  }
  return r;
}

std::array<double, 4> BoxRefiner::offsets(const cv::Mat& row) const {
  OSR_CHECK(trained(), "BoxRefiner::offsets: the refiner is not trained");
  OSR_CHECK(row.type() == CV_32F && row.rows == 1 && row.cols == feature_length_,
            "BoxRefiner::offsets: a CV_32F row of the refiner's feature length");
  const float* v = row.ptr<float>();
  std::array<double, 4> t{};
  for (int k = 0; k < 4; ++k) {
    const float* w = weights_.data() + static_cast<size_t>(k * (feature_length_ + 1));
    double s = w[feature_length_];
    for (int j = 0; j < feature_length_; ++j) s += static_cast<double>(w[j]) * v[j];
    t[static_cast<size_t>(k)] = std::clamp(s, -options_.max_offset, options_.max_offset);
  }
  return t;
}

cv::Rect2d BoxRefiner::refine(const cv::Rect2d& box, const cv::Mat& row) const {
  return apply_offsets(box, offsets(row));
}

BoxRefiner BoxRefiner::from_weights(std::vector<float> weights, int feature_length,
                                    const BoxRefinerOptions& o) {
  require_valid(o, "BoxRefiner::from_weights");
  OSR_CHECK(feature_length >= 1 && weights.size() == static_cast<size_t>(4 * (feature_length + 1)),
            "BoxRefiner::from_weights: 4 × (feature length + 1) weights");
  OSR_CHECK(std::all_of(weights.begin(), weights.end(), [](float w) { return std::isfinite(w); }),
            "BoxRefiner::from_weights: finite weights");
  BoxRefiner r;
  r.weights_ = std::move(weights);
  r.feature_length_ = feature_length;
  r.options_ = o;
  return r;
}

}  // namespace osr::vision
