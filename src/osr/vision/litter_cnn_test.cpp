// The verifier's CNN (dlib dnn): it learns shapes a forest on HOG would also tell apart, reads
// back to the same probabilities, and sits beside the forest in the rtrees_cnn verifier.

#include "osr/vision/litter_cnn.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "osr/core/error.hpp"
#include "osr/vision/litter_verifier.hpp"

namespace osr::vision {
namespace {

// A 32×32 crop of label `label` on grey noise: 0 nothing, 1 a lying bar, 2 a standing bar, 3 a
// disc; each drawn at a random place, size and brightness.
cv::Mat shape_crop(int label, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> shift(-3, 3), grey(90, 150), bright(200, 250);
  cv::Mat crop(LitterCnn::kSide, LitterCnn::kSide, CV_8UC3, cv::Scalar::all(grey(rng)));
  cv::Mat noise(crop.size(), CV_8UC3);
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(12));
  const cv::Point c(16 + shift(rng), 16 + shift(rng));
  const cv::Scalar colour(bright(rng), bright(rng), bright(rng));
  if (label == 1) cv::rectangle(crop, cv::Rect(c.x - 12, c.y - 3, 24, 6), colour, cv::FILLED);
  if (label == 2) cv::rectangle(crop, cv::Rect(c.x - 3, c.y - 12, 6, 24), colour, cv::FILLED);
  if (label == 3) cv::circle(crop, c, 8, colour, cv::FILLED);
  return crop + noise;
}

void shape_rows(int n, std::uint64_t seed, cv::Mat& rows, std::vector<int>& labels) {
  std::mt19937_64 rng(seed);
  rows.create(n, LitterCnn::kPixelValues, CV_32F);
  labels.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    labels[static_cast<size_t>(i)] = i % 4;
    LitterCnn::crop_values(shape_crop(i % 4, rng), rows.ptr<float>(i));
  }
}

int most_probable(const std::array<double, 4>& p) {
  return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
}

TEST(LitterCnnTest, LearnsShapesAndReadsBackToTheSameProbabilities) {
  cv::Mat rows, test;
  std::vector<int> labels, truth;
  shape_rows(320, 1, rows, labels);
  shape_rows(80, 2, test, truth);
  for (int width : {8, 16}) {
    LitterCnnOptions o;
    o.width = width;
    o.epochs = 8;
    o.batch = 32;
    const LitterCnn cnn = LitterCnn::train(rows, labels, o);
    ASSERT_TRUE(cnn.trained());
    EXPECT_EQ(cnn.width(), width);
    const LitterCnn back = LitterCnn::from_bytes(cnn.bytes(), width);
    int right = 0;
    for (int i = 0; i < test.rows; ++i) {
      const std::array<double, 4> p = cnn.probabilities(test.ptr<float>(i));
      double sum = 0;
      for (double v : p) sum += v;
      EXPECT_NEAR(sum, 1.0, 1e-9);
      right += most_probable(p) == truth[static_cast<size_t>(i)];
      const std::array<double, 4> q = back.probabilities(test.ptr<float>(i));
      for (size_t k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(q[k], p[k]);
    }
    EXPECT_GE(right, 76) << "of 80 held-out crops, width " << width;
    // A cut network, or one of the other width, is refused.
    std::vector<std::uint8_t> cut = cnn.bytes();
    cut.resize(cut.size() / 2);
    EXPECT_THROW(LitterCnn::from_bytes(cut, width), std::runtime_error);
    EXPECT_THROW(LitterCnn::from_bytes(cnn.bytes(), 24 - width), std::runtime_error);
    o.epochs = 0;
    EXPECT_THROW(LitterCnn::train(rows, labels, o), InvalidOptions);
  }
  EXPECT_THROW(LitterCnn::from_bytes({}, 12), InvalidOptions);
}

// Frames holding one shape each; the verifier's rows of the box around it.
void shape_frames(int n, std::uint64_t seed, const VerifierOptions& o, cv::Mat& rows,
                  std::vector<int>& labels) {
  std::mt19937_64 rng(seed);
  rows.release();
  labels.clear();
  for (int i = 0; i < n; ++i) {
    cv::Mat frame(64, 64, CV_8UC3, cv::Scalar::all(120));
    cv::Mat crop;
    cv::resize(shape_crop(i % 4, rng), crop, cv::Size(40, 40));
    crop.copyTo(frame(cv::Rect(12, 12, 40, 40)));
    rows.push_back(LitterVerifier::features(frame, cv::Rect(17, 17, 30, 30), o));
    labels.push_back(i % 4);
  }
}

TEST(LitterCnnTest, TheForestWithTheCnnRoundTripsAndWeighsTheCnnAsAsked) {
  VerifierOptions o;
  o.classifier = "rtrees_cnn";
  o.trees = 20;
  o.max_depth = 8;
  o.cnn_epochs = 6;
  EXPECT_EQ(LitterVerifier::feature_length(o),
            LitterVerifier::descriptor_length(o) + LitterCnn::kPixelValues);
  cv::Mat rows, test;
  std::vector<int> labels, truth;
  shape_frames(240, 3, o, rows, labels);
  shape_frames(40, 4, o, test, truth);
  LitterVerifier v = LitterVerifier::train(rows, labels, o);
  const LitterVerifier back = LitterVerifier::deserialise(v.serialise(), o);
  EXPECT_THROW(LitterVerifier::deserialise(v.serialise().substr(0, 200), o), std::runtime_error);
  int right = 0;
  std::vector<Verdict> blended;
  for (int i = 0; i < test.rows; ++i) {
    const Verdict d = v.classify_features(test.row(i));
    const Verdict b = back.classify_features(test.row(i));
    EXPECT_DOUBLE_EQ(b.confidence, d.confidence);
    EXPECT_EQ(b.kind, d.kind);
    const int label = truth[static_cast<size_t>(i)];
    right +=
        label == 0 ? d.confidence < 0.5 : d.confidence >= 0.5 && static_cast<int>(d.kind) == label;
    blended.push_back(d);
  }
  EXPECT_GE(right, 36) << "of 40 held-out frames";
  // With no weight the CNN is not heard; with all of it, only the CNN is, where it is asked.
  v.set_cnn_blend(0.0, 0.0);
  int differ = 0;
  for (int i = 0; i < test.rows; ++i)
    differ +=
        v.classify_features(test.row(i)).confidence != blended[static_cast<size_t>(i)].confidence;
  EXPECT_GT(differ, 0);
  EXPECT_THROW(v.set_cnn_blend(0.2, 1.5), InvalidOptions);
}

}  // namespace
}  // namespace osr::vision
