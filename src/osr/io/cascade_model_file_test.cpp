#include "osr/io/cascade_model_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "osr/io/config_error.hpp"
#include "osr/io/eigen_model_file.hpp"
#include "osr/synthetic/synthetic_bottles.hpp"

namespace osr::io {
namespace {

// A verifier trained on n random rows, labels cycling 0 … 3 and written into column 0: enough
// to test the file, not detection.
vision::LitterCascadeModel tiny_model(const vision::VerifierOptions& o, int n = 40) {
  cv::Mat rows(n, vision::LitterVerifier::feature_length(o), CV_32F);
  cv::randu(rows, 0, 1);
  std::vector<int> labels(n);
  for (int i = 0; i < n; ++i) {
    labels[i] = i % 4;
    rows.at<float>(i, 0) = static_cast<float>(3 * labels[i]);
  }
  vision::LitterCascadeModel m;
  m.verifier = vision::LitterVerifier::train(rows, labels, o);
  m.trained_on = "random rows";
  m.options.min_confidence = 0.4;
  m.options.proposals.ground_windows = {40, 120};
  return m;
}

vision::LitterCascadeModel tiny_model() {
  vision::VerifierOptions o;
  o.trees = 5;
  o.max_depth = 4;
  o.chroma_hog = true;
  return tiny_model(o);
}

// A model read back gives the same verdicts as the one written, on random rows of values in
// [0, high) (255: the CNN's pixels) with the label in column 0, as tiny_model's.
void expect_same_verdicts(const vision::LitterCascadeModel& m,
                          const vision::LitterCascadeModel& back, double high) {
  cv::Mat row(1, vision::LitterVerifier::feature_length(m.verifier.options()), CV_32F);
  for (int label = 0; label < 4; ++label) {
    cv::randu(row, 0, high);
    row.at<float>(0, 0) = static_cast<float>(3 * label);
    const vision::Verdict a = m.verifier.classify_features(row);
    const vision::Verdict b = back.verifier.classify_features(row);
    EXPECT_DOUBLE_EQ(b.confidence, a.confidence);
    EXPECT_EQ(b.kind, a.kind);
  }
}

// The same with a linear SVM verifier: the classifier and its options travel in the file.
TEST(CascadeModelFileTest, AnSvmVerifierRoundTripsWithItsClassifier) {
  vision::VerifierOptions o;
  o.classifier = "svm";
  o.svm_c = 0.5;
  const vision::LitterCascadeModel m = tiny_model(o, 60);
  const vision::LitterCascadeModel back = decode_cascade_model(encode_cascade_model(m), "m.osr");
  EXPECT_EQ(back.verifier.options().classifier, "svm");
  EXPECT_EQ(back.verifier.options().svm_c, 0.5);
  expect_same_verdicts(m, back, 1);
  // A forest's file names no classifier (as files before the choice) and reads as rtrees.
  const std::string forest = encode_cascade_model(tiny_model());
  EXPECT_EQ(forest.find("\"classifier\""), std::string::npos);
  EXPECT_EQ(decode_cascade_model(forest, "m.osr").verifier.options().classifier, "rtrees");
}

// The forest with its CNN: the network travels in the verifier's text, the blend in the options.
TEST(CascadeModelFileTest, AForestWithItsCnnRoundTrips) {
  vision::VerifierOptions o;
  o.classifier = "rtrees_cnn";
  o.trees = 5;
  o.max_depth = 4;
  o.cnn_epochs = 1;
  o.cnn_gate = 0.1;
  o.cnn_weight = 0.7;
  const vision::LitterCascadeModel m = tiny_model(o, 40);
  const std::string bytes = encode_cascade_model(m);
  const vision::LitterCascadeModel back = decode_cascade_model(bytes, "m.osr");
  EXPECT_EQ(back.verifier.options().classifier, "rtrees_cnn");
  EXPECT_EQ(back.verifier.options().cnn_gate, 0.1);
  EXPECT_EQ(back.verifier.options().cnn_weight, 0.7);
  expect_same_verdicts(m, back, 255);
}

std::string cascade_decode_error(const std::string& bytes) {
  try {
    decode_cascade_model(bytes, "m.osr");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

TEST(CascadeModelFileTest, RoundTripKeepsOptionsAndVerdicts) {
  const vision::LitterCascadeModel m = tiny_model();
  const std::string path =
      (std::filesystem::temp_directory_path() / ("osr_cascade_" + std::to_string(getpid())))
          .string();
  write_cascade_model(m, path);
  EXPECT_EQ(model_file_method(path), "cascade");
  const vision::LitterCascadeModel back = read_cascade_model(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.trained_on, m.trained_on);
  EXPECT_EQ(back.options.min_confidence, 0.4);
  EXPECT_EQ(back.options.proposals.ground_windows, (std::vector<int>{40, 120}));
  EXPECT_EQ(back.verifier.options().trees, 5);
  EXPECT_TRUE(back.verifier.options().chroma_hog);
  cv::Mat row(1, vision::LitterVerifier::feature_length(m.verifier.options()), CV_32F);
  cv::randu(row, 0, 1);
  row.at<float>(0, 0) = 2;
  EXPECT_DOUBLE_EQ(back.verifier.classify_features(row).confidence,
                   m.verifier.classify_features(row).confidence);
}

TEST(CascadeModelFileTest, TheProposalsTextureGainRoundTrips) {
  vision::LitterCascadeModel m = tiny_model();
  m.options.proposals.texture_gain = 0;  // off
  EXPECT_EQ(decode_cascade_model(encode_cascade_model(m), "m.osr").options.proposals.texture_gain,
            0.0);
  m.options.proposals.texture_gain = 2.5;
  EXPECT_EQ(decode_cascade_model(encode_cascade_model(m), "m.osr").options.proposals.texture_gain,
            2.5);
}

// A box refiner on random rows: its weights and refine_from come back, and a refiner whose
// feature length is not the verifier's is refused with the key named.
TEST(CascadeModelFileTest, TheBoxRefinerRoundTripsAndAMismatchedOneIsRefused) {
  vision::LitterCascadeModel m = tiny_model();
  const int len = vision::LitterVerifier::feature_length(m.verifier.options());
  cv::Mat rows(30, len, CV_32F);
  cv::randu(rows, 0, 1);
  std::vector<cv::Rect2d> boxes, truths;
  for (int i = 0; i < rows.rows; ++i) {
    boxes.emplace_back(10, 10, 20, 20);
    truths.emplace_back(10 + rows.at<float>(i, 0), 10, 20 + 5 * rows.at<float>(i, 1), 20);
  }
  m.refiner = vision::BoxRefiner::train(rows, boxes, truths, {});
  m.options.refine_from = 0.35;
  const vision::LitterCascadeModel back = decode_cascade_model(encode_cascade_model(m), "m.osr");
  ASSERT_TRUE(back.refiner.trained());
  EXPECT_EQ(back.options.refine_from, 0.35);
  EXPECT_EQ(back.refiner.weights(), m.refiner.weights());
  // Without a refiner the file has none, and reads back without one.
  EXPECT_FALSE(decode_cascade_model(encode_cascade_model(tiny_model()), "m.osr").refiner.trained());
  // A refiner for other features.
  cv::Mat short_rows = rows.colRange(0, 10).clone();
  m.refiner = vision::BoxRefiner::train(short_rows, boxes, truths, {});
  EXPECT_NE(cascade_decode_error(encode_cascade_model(m)).find("refiner.feature_length"),
            std::string::npos);
}

TEST(CascadeModelFileTest, CorruptTruncatedAndWrongMethodFilesGiveOneClearError) {
  const std::string bytes = encode_cascade_model(tiny_model());
  EXPECT_NE(cascade_decode_error(bytes.substr(0, bytes.size() / 2)).find("truncated"),
            std::string::npos);
  EXPECT_NE(cascade_decode_error(bytes.substr(0, 10)).find("truncated"), std::string::npos);
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x20;
  EXPECT_NE(cascade_decode_error(flipped).find("hash"), std::string::npos);
  EXPECT_NE(cascade_decode_error("not a model at all").find("OSRCASCD"), std::string::npos);
  std::string version = bytes;
  version[8] = 9;
  EXPECT_NE(cascade_decode_error(version).find("version"), std::string::npos);
  // An eigenspace model handed to the cascade reader says so.
  vision::TrainingOptions t;
  t.k = 3;
  const auto r = vision::train_eigen_model(synthetic::synthetic_template_set(2, 4), t);
  ASSERT_TRUE(r.model);
  EXPECT_NE(cascade_decode_error(encode_eigen_model(*r.model)).find("eigenspace"),
            std::string::npos);
  EXPECT_THROW(read_cascade_model("/nonexistent/model.osr"), InputError);
}

}  // namespace
}  // namespace osr::io
