#pragma once
// A small convolutional network (dlib's dnn, trained on the CPU) that looks at a box's crop
// itself rather than at hand-made descriptors: the verifier's second opinion on the boxes its
// forest already finds likely (classifier "rtrees_cnn", docs/vision.md "A CNN beside the
// forest"). Three 3×3 convolution + ReLU + 2×2 max-pool stages (w, 2w and 4w filters: w = 8,
// the default, keeps the cascade's frame rate; w = 16 is more accurate and slower) on the
// 32×32 colour crop, a 64-unit hidden layer and a softmax over the four LitterKind labels.

#include <array>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace osr::vision {

struct LitterCnnOptions {
  int width = 8;                // filters of the first convolution: 8 or 16
  int epochs = 12;              // passes over the training crops
  int batch = 64;               // crops per step
  double learning_rate = 1e-3;  // Adam's; divided by 10 for the last quarter of the epochs
  std::uint64_t seed = 1;       // the order of the crops and their mirroring
  std::string validate() const;
};

class LitterCnn {
 public:
  static constexpr int kSide = 32;  // crops are kSide × kSide BGR
  static constexpr int kPixelValues = kSide * kSide * 3;

  LitterCnn();
  ~LitterCnn();
  LitterCnn(LitterCnn&&) noexcept;
  LitterCnn& operator=(LitterCnn&&) noexcept;

  // The crop as the network reads it: `pixels` points at kPixelValues floats, BGR interleaved
  // row by row, 0 … 255 (what crop_values writes).
  static void crop_values(const cv::Mat& crop_bgr, float* pixels);

  // Rows CV_32F n × kPixelValues (crop_values each), labels 0 … 3; mirrored crops are
  // added at random. Throws InvalidOptions on bad options.
  static LitterCnn train(const cv::Mat& crops, const std::vector<int>& labels,
                         const LitterCnnOptions& o);
  bool trained() const;
  // P(label) for labels 0 … 3. Safe to call from several threads at once.
  std::array<double, 4> probabilities(const float* pixels) const;

  // dlib's serialisation of the network, and back (throws std::runtime_error when bad).
  std::vector<std::uint8_t> bytes() const;
  static LitterCnn from_bytes(const std::vector<std::uint8_t>& bytes, int width);
  int width() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace osr::vision
