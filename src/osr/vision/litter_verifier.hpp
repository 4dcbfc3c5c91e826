#pragma once
// The trained verifier of the litter cascade (issue 11): a box proposed in a BGR frame is
// described by a HOG descriptor of its crop with some context (OpenCV objdetect), its colour
// contrast against the ring around it, its shape and where it lies in the frame; a random
// forest (OpenCV ml RTrees) trained on simulator street scenes says background, lying bottle,
// standing bottle or can, and its vote share is the confidence. The alternatives measured
// against it (docs/vision.md "Why RTrees"): OpenCV ml SVMs, linear or RBF (litter_svm.hpp).

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace osr::vision {

// What the robot picks up, and "nothing" (label 0 in training).
enum class LitterKind : int { kBackground = 0, kBottleLying = 1, kBottleStanding = 2, kCan = 3 };
inline constexpr int kLitterLabels = 4;
const char* to_string(LitterKind k);  // "background", "bottle_lying", "bottle_standing", "can"

struct VerifierOptions {
  int crop_size = 32;     // the crop (box + context) is resized to crop_size² for HOG
  double context = 0.25;  // the crop extends the box by this share of its size on each side
  // Also HOG of the crop's chroma ‖(a*, b*)‖: a coloured cap or label against a grey ground has
  // edges that the lightness may lack (model files before it read as false).
  bool chroma_hog = true;
  int trees = 120;           // RTrees: trees in the forest
  int max_depth = 18;        // RTrees: depth of each tree (14 before; docs/vision.md)
  int min_sample_count = 3;  // RTrees: fewest samples in a split node
  // The classifier: "rtrees" (the forest), "svm" (linear), "svm_rbf", or "rtrees_cnn" (the
  // forest, and a small CNN on the crop of each box the forest finds likely; model files
  // before the choice read as rtrees).
  std::string classifier = "rtrees";
  // SVMs: the soft margin's C; 0 = the best on the tuning seeds, 0.1 linear, 3 RBF
  double svm_c = 0;
  double svm_gamma = 0;        // svm_rbf: the kernel's gamma on standardised features (0 = 1/n)
  int svm_max_background = 0;  // SVMs: background samples trained on, a random subset (0 = all)
  // rtrees_cnn: the CNN is asked about boxes the forest gives at least cnn_gate, and its class
  // probabilities weigh cnn_weight against the forest's vote shares.
  double cnn_gate = 0.4;
  double cnn_weight = 0.5;
  int cnn_epochs = 12;
  // rtrees_cnn: filters of the CNN's first layer, 8 or 16 (16: more accurate, too slow for the
  // cascade's 30 frames/s here; docs/vision.md).
  int cnn_width = 8;
  std::string validate() const;
};

// One labelled box of a frame, for training.
struct VerifierSample {
  cv::Rect box;
  LitterKind label = LitterKind::kBackground;
};

// The forest's: the most voted litter kind and the share of trees voting any litter kind. The
// SVMs': the kind SVM's label and the litter SVM's Platt-scaled P(litter). rtrees_cnn's: the
// forest's shares and the CNN's probabilities, weighed, where the forest reaches cnn_gate.
struct Verdict {
  LitterKind kind = LitterKind::kBackground;  // the litter kind (never background)
  double confidence = 0;                      // in [0, 1]: how sure it is litter
};

class LitterVerifier {
 public:
  LitterVerifier();  // untrained
  ~LitterVerifier();
  LitterVerifier(LitterVerifier&&) noexcept;
  LitterVerifier& operator=(LitterVerifier&&) noexcept;

  // The feature row of a box of a CV_8UC3 BGR frame (CV_32F, 1 × feature_length()): the
  // descriptor (HOG and colour cues, descriptor_length() values: what the box refiner reads),
  // then for rtrees_cnn the crop's pixels.
  static cv::Mat features(const cv::Mat& bgr, const cv::Rect& box, const VerifierOptions& o);
  // The descriptor alone (1 × descriptor_length()), without the pixels: the box refiner's row.
  static cv::Mat descriptor(const cv::Mat& bgr, const cv::Rect& box, const VerifierOptions& o);
  static int feature_length(const VerifierOptions& o);
  static int descriptor_length(const VerifierOptions& o);

  // Trains on feature rows (CV_32F, n × feature_length) with labels (LitterKind, n of them).
  // Throws InvalidOptions on bad options; OSR_CHECK on mismatched sizes or a single class.
  static LitterVerifier train(const cv::Mat& features, const std::vector<int>& labels,
                              const VerifierOptions& options);

  bool trained() const;
  const VerifierOptions& options() const;
  // rtrees_cnn: where the CNN is asked and how much it weighs, changed after training (throws
  // InvalidOptions outside [0, 1]).
  void set_cnn_blend(double cnn_gate, double cnn_weight);
  Verdict classify(const cv::Mat& bgr, const cv::Rect& box) const;
  Verdict classify_features(const cv::Mat& row) const;

  // The forest (or the SVMs) as OpenCV's YAML text, and back (throws std::runtime_error on
  // bad text); the options say which classifier the text holds.
  std::string serialise() const;
  static LitterVerifier deserialise(const std::string& text, const VerifierOptions& options);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace osr::vision
