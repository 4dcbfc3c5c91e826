#pragma once
// A learned correction of a proposal's box (issue 11). A proposal is often loose: a standing
// bottle's cap without its clear body, a lying bottle with its shadow. Ridge regression (Eigen)
// from the verifier's feature row of the box (HOG of the box and its context, its colour, shape
// and place) to the offsets of the object's true box, parametrised as in R-CNN:
//   t_x = (x_g − x_p) / w_p,  t_y = (y_g − y_p) / h_p   (centres)
//   t_w = log(w_g / w_p),     t_h = log(h_g / h_p).
// The cascade scores the moved box again and keeps whichever the verifier prefers.

#include <array>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

namespace osr::vision {

struct BoxRefinerOptions {
  // λ of the ridge on standardised features: W minimises ‖XW − T‖²/n + λ‖W‖². Tuning seeds
  // 500–539: λ 1: P 0.884 / R 0.830; 0.1: 0.898 / 0.868; 0.01: 0.907 / 0.877; 0.001: 0.908 /
  // 0.882 (2–4 m R 0.663, 0.750, 0.717, 0.772).
  double ridge = 0.001;
  // Offsets larger than this (|t_x|, |t_y|, |t_w|, |t_h|) are clipped: a linear model far from
  // its training data should not throw a box across the frame.
  double max_offset = 1.0;
  std::string validate() const;
};

class BoxRefiner {
 public:
  // Learns from feature rows (CV_32F, n × F) of boxes and the true boxes they should become.
  // OSR_CHECK on mismatched sizes or fewer samples than 2.
  static BoxRefiner train(const cv::Mat& features, const std::vector<cv::Rect2d>& boxes,
                          const std::vector<cv::Rect2d>& truths, const BoxRefinerOptions& options);

  bool trained() const { return !weights_.empty(); }
  int feature_length() const { return feature_length_; }
  const BoxRefinerOptions& options() const { return options_; }

  // The offsets (t_x, t_y, t_w, t_h) predicted for a feature row, clipped to max_offset.
  std::array<double, 4> offsets(const cv::Mat& feature_row) const;
  // The box moved by the predicted offsets.
  cv::Rect2d refine(const cv::Rect2d& box, const cv::Mat& feature_row) const;

  // Row-major 4 × (F + 1) weights (the last column the bias) for the model file, and back.
  const std::vector<float>& weights() const { return weights_; }
  static BoxRefiner from_weights(std::vector<float> weights, int feature_length,
                                 const BoxRefinerOptions& options);

 private:
  std::vector<float> weights_;
  int feature_length_ = 0;
  BoxRefinerOptions options_;
};

// The offsets that move `box` onto `truth` (R-CNN's parametrisation above), and back.
std::array<double, 4> box_offsets(const cv::Rect2d& box, const cv::Rect2d& truth);
cv::Rect2d apply_offsets(const cv::Rect2d& box, const std::array<double, 4>& t);

// A training sample for the refiner: the box stretched by e^u, u uniform in ±max_stretch, along
// each axis, and its centre moved by up to ±max_shift of the stretched size.
cv::Rect2d randomly_moved(const cv::Rect2d& box, std::mt19937_64& rng, double max_shift = 0.3,
                          double max_stretch = 0.4);

}  // namespace osr::vision
