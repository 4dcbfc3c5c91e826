#pragma once
// The SVM alternative to the verifier's forest (OpenCV ml SVM; docs/vision.md "Why RTrees"):
// every feature is standardised on the training rows, a two-class SVM says litter or
// background, and Platt scaling fitted on held-out training rows maps its decision value to a
// confidence in [0, 1]; a second, multiclass SVM trained on the litter rows names the kind.

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <string>
#include <vector>

#include "osr/vision/platt_scaling.hpp"

namespace osr::vision {

struct LitterSvmOptions {
  bool rbf = false;        // the kernel: linear, or a Gaussian RBF
  double c = 0.1;          // the soft margin's C (both SVMs)
  double gamma = 0;        // RBF: exp(-gamma ‖x - y‖²) on standardised rows (0 = 1 / columns)
  int max_background = 0;  // background rows kept for training, a random subset (0 = all)
  double held_out = 0.2;   // share of the rows kept out of the SVM to fit the logistic on
};

struct LitterSvmVerdict {
  int kind = 1;           // the kind SVM's litter label (1 … 3), never 0
  double confidence = 0;  // P(litter) from the logistic
};

class LitterSvm {
 public:
  // Rows CV_32F n × columns; labels 0 (background) … 3; both background and litter present.
  static LitterSvm train(const cv::Mat& rows, const std::vector<int>& labels,
                         const LitterSvmOptions& o);
  bool trained() const;
  LitterSvmVerdict classify(const cv::Mat& row) const;
  // Inside an open map. OpenCV also writes a linear SVM's support vectors beside the weight
  // vector it predicts with (for getUncompressedSupportVectors), 99 % of the text:
  // without_uncompressed_vectors drops them from the text; reading does without them.
  void write(cv::FileStorage& fs) const;
  static LitterSvm read(const cv::FileNode& node);  // throws std::runtime_error when bad
  static std::string without_uncompressed_vectors(const std::string& yaml);

 private:
  cv::Mat mean_, inverse_spread_;  // 1 × columns: (x - mean) · inverse_spread standardises
  cv::Ptr<cv::ml::SVM> litter_, kind_;
  PlattScaling platt_;
  int only_kind_ = 0;  // when the training held one litter kind, no kind SVM: this label
};

}  // namespace osr::vision
