#include "osr/vision/eigen_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "osr/core/error.hpp"
#include "osr/vision/subspace_detector.hpp"
#include "osr/vision/vision_test_util.hpp"

namespace osr::vision {
namespace {

// Eigen-images are stored as float: dot products over N = 16 500 pixels carry ~1e-7·√N error.
constexpr double kFloatBasisTolerance = 1e-5;

Eigen::MatrixXd basis_matrix(const EigenModel& m) {
  Eigen::MatrixXd u(m.pixels(), m.k + 1);
  for (int i = 0; i <= m.k; ++i)
    for (int p = 0; p < m.pixels(); ++p) u(p, i) = m.eigen_image(i)[p];
  return u;
}

TEST(EigenModelTest, BasisIsOrthonormalAndZeroMean) {
  const auto set = testing::trained_set(4, 12, 20);
  const EigenModel& m = set.model;
  ASSERT_EQ(m.k, 20);
  ASSERT_EQ(m.templates, 48);
  EXPECT_TRUE(m.validate().empty()) << m.validate();
  const Eigen::MatrixXd u = basis_matrix(m);
  const Eigen::MatrixXd gram = u.transpose() * u;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(m.k + 1, m.k + 1)).cwiseAbs().maxCoeff(),
            kFloatBasisTolerance);
  for (int i = 0; i <= m.k; ++i) EXPECT_NEAR(u.col(i).sum(), 0.0, kFloatBasisTolerance * 10);
}

TEST(EigenModelTest, SingularValuesFallAndProportionsRiseToOne) {
  const auto set = testing::trained_set(4, 12, 20);
  const EigenModel& m = set.model;
  ASSERT_GT(m.rank(), 20);
  for (int i = 1; i < m.rank(); ++i) {
    EXPECT_LE(m.singular_values[i], m.singular_values[i - 1]);
    EXPECT_GT(m.cumulative_d[i], m.cumulative_d[i - 1]);
    // With falling d, the energy (d²) form is never below the d form of Eq. 15.
    EXPECT_GE(m.cumulative_energy[i] + 1e-12, m.cumulative_d[i]);
  }
  EXPECT_NEAR(m.cumulative_d.back(), 1.0, 1e-12);
  EXPECT_NEAR(m.cumulative_energy.back(), 1.0, 1e-12);
}

TEST(EigenModelTest, FullRankModelScoresEveryTemplateOne) {
  // 12 templates, centred Q has rank 11: u_0 … u_11 span every template, so R(t_l) = 1; without
  // u_0 the mean direction is missing and R < 1.
  const auto set = testing::trained_set(1, 12, 50);
  const EigenModel& m = set.model;
  EXPECT_EQ(m.rank(), 11);
  EXPECT_EQ(m.k, 11);
  for (double r : template_self_scores(m, true)) EXPECT_NEAR(r, 1.0, kFloatBasisTolerance);
  for (double r : template_self_scores(m, false)) EXPECT_LT(r, 0.999);
  // The same through the image path: each template's own window scores 1.
  for (size_t l = 0; l < set.templates.size(); l += 5)
    EXPECT_NEAR(direct_score(m, set.templates[l], 0, 0), 1.0, 1e-4);
}

TEST(EigenModelTest, TrainingKClampsToRankAndSaysSo) {
  TrainingOptions o;
  o.k = 50;
  const auto r = train_eigen_model(synthetic::synthetic_template_set(1, 12), o);
  ASSERT_TRUE(r.model);
  EXPECT_TRUE(r.k_clamped);
  EXPECT_EQ(r.model->k, 11);
}

TEST(EigenModelTest, CumulativeProportionChoosesSmallestK) {
  const auto templates = synthetic::synthetic_template_set(4, 12);
  TrainingOptions o;
  o.cumulative = 0.5;
  const auto r = train_eigen_model(templates, o);
  ASSERT_TRUE(r.model);
  const EigenModel& m = *r.model;
  ASSERT_GE(m.k, 1);
  EXPECT_GE(m.cumulative_d[m.k - 1], 0.5);
  if (m.k >= 2) {
    EXPECT_LT(m.cumulative_d[m.k - 2], 0.5);
  }
}

TEST(EigenModelTest, NoiseScoresAboutKOverN) {
  // A random patch's energy spreads evenly over N dimensions: E[R] = (K+1)/(N−1) (zero-mean).
  const auto set = testing::trained_set(4, 12, 20);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> gray(0, 255);
  cv::Mat noise(300, 300, CV_8UC1);
  for (int r = 0; r < noise.rows; ++r)
    for (int c = 0; c < noise.cols; ++c) noise.at<unsigned char>(r, c) = gray(rng);
  double sum = 0;
  int count = 0;
  for (int y = 0; y + 110 <= noise.rows; y += 19)
    for (int x = 0; x + 150 <= noise.cols; x += 23) {
      sum += direct_score(set.model, noise, x, y);
      ++count;
    }
  const double expected = 21.0 / (150 * 110 - 1);
  EXPECT_NEAR(sum / count, expected, 0.3 * expected);
}

TEST(EigenModelTest, SummaryOfScores) {
  const ScoreSummary s = summarise_scores({0.1, 0.9, 0.5, 0.7, 0.3}, 0.7);
  EXPECT_DOUBLE_EQ(s.min, 0.1);
  EXPECT_DOUBLE_EQ(s.max, 0.9);
  EXPECT_DOUBLE_EQ(s.median, 0.5);
  EXPECT_DOUBLE_EQ(s.mean, 0.5);
  EXPECT_DOUBLE_EQ(s.fraction_at_or_above, 0.4);
}

TEST(EigenModelTest, BadTemplatesAreRefusedWithAReason) {
  EXPECT_FALSE(train_eigen_model({}, {}).model);
  EXPECT_EQ(train_eigen_model({}, {}).error, "no templates");
  const cv::Mat flat(110, 150, CV_8UC1, cv::Scalar(40));
  const auto r = train_eigen_model({synthetic::render_bottle_template({}, 0, 0.3), flat}, {});
  EXPECT_FALSE(r.model);
  EXPECT_NE(r.error.find("template 1 is flat"), std::string::npos) << r.error;
  const cv::Mat colour(110, 150, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_FALSE(train_eigen_model({colour}, {}).model);
  TrainingOptions bad;
  bad.width = 0;
  EXPECT_THROW(train_eigen_model({flat}, bad), InvalidOptions);  // bad options are no template
}

TEST(EigenModelTest, GivenObjectBoxesAreScaledToTheModelSize) {
  // Templates on a textured floor: brightness cannot find the bottle, the caller's box can.
  std::vector<cv::Mat> templates = synthetic::synthetic_template_set(1, 4);
  for (cv::Mat& t : templates) t += cv::Scalar(60);
  std::vector<cv::Rect2f> boxes;
  for (int l = 0; l < 4; ++l) boxes.emplace_back(10.0f + l, 20.0f, 100.0f, 50.0f);
  TrainingOptions o;
  o.width = 75;  // half the templates' 150×110
  o.height = 55;
  o.k = 2;
  const auto r = train_eigen_model(templates, o, boxes);
  ASSERT_TRUE(r.model) << r.error;
  for (int l = 0; l < 4; ++l) {
    const float* b = r.model->template_boxes.data() + 4 * l;
    EXPECT_FLOAT_EQ(b[0], (10.0f + l) / 2);
    EXPECT_FLOAT_EQ(b[1], 10.0f);
    EXPECT_FLOAT_EQ(b[2], 50.0f);
    EXPECT_FLOAT_EQ(b[3], 25.0f);
  }
  // Without boxes every pixel is brighter than the background test: the whole window.
  const auto whole = train_eigen_model(templates, o);
  ASSERT_TRUE(whole.model);
  EXPECT_FLOAT_EQ(whole.model->template_boxes[2], 75.0f);
  boxes.pop_back();
  const auto mismatch = train_eigen_model(templates, o, boxes);
  EXPECT_FALSE(mismatch.model);
  EXPECT_EQ(mismatch.error, "object boxes do not match the templates");
}

TEST(EigenModelTest, ReconstructionFromKPlusOneCoefficientsIsTheSelfScore) {
  const auto set = testing::trained_set(2, 12, 20);
  // A reconstruction from K+1 coefficients is close to its template (R = ‖reconstruction‖²).
  const cv::Mat t = normalise_template(set.templates[3], 150, 110);
  const cv::Mat r = reconstruct(set.model, t);
  EXPECT_NEAR(r.dot(t), template_self_scores(set.model, true)[3], 1e-5);
}

}  // namespace
}  // namespace osr::vision
