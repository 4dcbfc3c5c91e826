// The SVM alternative to the verifier's forest, and the Platt scaling that makes its margin a
// confidence.

#include <gtest/gtest.h>

#include <random>

#include "osr/vision/litter_verifier.hpp"
#include "osr/vision/platt_scaling.hpp"

namespace osr::vision {
namespace {

TEST(PlattScalingTest, RecoversTheLogisticTheLabelsWereDrawnFrom) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> value(-4, 4), coin(0, 1);
  std::vector<double> f;
  std::vector<bool> positive;
  const PlattScaling truth{-1.5, 0.5};
  for (int i = 0; i < 20000; ++i) {
    f.push_back(value(rng));
    positive.push_back(coin(rng) < truth.probability(f.back()));
  }
  const PlattScaling p = fit_platt_scaling(f, positive);
  EXPECT_NEAR(p.a, truth.a, 0.1);
  EXPECT_NEAR(p.b, truth.b, 0.1);
  // Far from the margin the probability saturates inside [0, 1], without overflow.
  EXPECT_NEAR(p.probability(1e6), 1.0, 1e-12);
  EXPECT_NEAR(p.probability(-1e6), 0.0, 1e-12);
  EXPECT_THROW(fit_platt_scaling({1, 2}, {true, true}), std::exception);
}

TEST(PlattScalingTest, SeparableValuesGiveAFiniteSteepLogistic) {
  const PlattScaling p =
      fit_platt_scaling({-3, -2, -1, 1, 2, 3}, {false, false, false, true, true, true});
  EXPECT_LT(p.a, 0);  // larger decision values are the positives
  EXPECT_GT(p.probability(3), 0.75);
  EXPECT_LT(p.probability(-3), 0.25);
  EXPECT_NEAR(p.probability(0), 0.5, 1e-6);
}

// Rows of noise with each litter kind lifted in ten columns of its own: trivially separable.
void separable_rows(int n, std::uint64_t seed, const VerifierOptions& o, cv::Mat& rows,
                    std::vector<int>& labels) {
  std::mt19937_64 rng(seed);
  rows.create(n, LitterVerifier::feature_length(o), CV_32F);
  cv::randn(rows, 0, 0.1);
  labels.assign(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const int label = i % 2 ? 0 : 1 + (i / 2) % 3;  // half background, the rest three kinds
    labels[static_cast<size_t>(i)] = label;
    for (int c = 10 * label; label > 0 && c < 10 * label + 10; ++c) rows.at<float>(i, c) += 1.0f;
  }
}

TEST(LitterVerifierTest, TheSvmClassifiersSeparateASeparableSetAndRoundTrip) {
  for (const char* classifier : {"svm", "svm_rbf"}) {
    VerifierOptions o;
    o.chroma_hog = false;
    o.crop_size = 16;  // 45 columns: far fewer than the rows
    o.classifier = classifier;
    o.svm_c = 1;
    cv::Mat rows, test;
    std::vector<int> labels, truth;
    separable_rows(400, 1, o, rows, labels);
    const LitterVerifier v = LitterVerifier::train(rows, labels, o);
    ASSERT_TRUE(v.trained()) << classifier;
    separable_rows(60, 2, o, test, truth);
    // The text holds no uncompressed support vectors, and reads back to the same verdicts.
    EXPECT_EQ(v.serialise().find("uncompressed"), std::string::npos) << classifier;
    const LitterVerifier back = LitterVerifier::deserialise(v.serialise(), o);
    for (int i = 0; i < test.rows; ++i) {
      const Verdict d = v.classify_features(test.row(i));
      EXPECT_GE(d.confidence, 0.0);
      EXPECT_LE(d.confidence, 1.0);
      if (truth[static_cast<size_t>(i)] == 0) {
        EXPECT_LT(d.confidence, 0.2) << classifier << " row " << i;
      } else {
        EXPECT_GT(d.confidence, 0.8) << classifier << " row " << i;
        EXPECT_EQ(static_cast<int>(d.kind), truth[static_cast<size_t>(i)]) << classifier;
      }
      const Verdict b = back.classify_features(test.row(i));
      EXPECT_DOUBLE_EQ(b.confidence, d.confidence);
      EXPECT_EQ(b.kind, d.kind);
    }
    // A forest's text is no SVM's, and an SVM's no forest's.
    VerifierOptions forest = o;
    forest.classifier = "rtrees";
    EXPECT_THROW(LitterVerifier::deserialise(v.serialise(), forest), std::runtime_error);
  }
  VerifierOptions bad;
  bad.classifier = "boost";
  EXPECT_FALSE(bad.validate().empty());
  bad = {};
  bad.svm_c = -1;
  EXPECT_FALSE(bad.validate().empty());
}

}  // namespace
}  // namespace osr::vision
