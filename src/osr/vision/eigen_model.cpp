#include "osr/vision/eigen_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"

namespace osr::vision {

namespace {

// Singular values below this share of d_1 count as zero (rank of Q).
constexpr double kRankTolerance = 1e-9;
// A template whose zero-mean norm is below this (per pixel, in gray levels) is flat.
constexpr double kFlatTemplateStd = 1e-6;

Eigen::Map<const Eigen::VectorXf> eigen_row(const EigenModel& m, int i) {
  return Eigen::Map<const Eigen::VectorXf>(m.eigen_image(i), m.pixels());
}

// A box in a template's own pixels, in the pixels of the template resized to width×height,
// clipped to it.
cv::Rect2f resized_box(const cv::Rect2f& box, cv::Size own, int width, int height) {
  const float sx = static_cast<float>(width) / own.width;
  const float sy = static_cast<float>(height) / own.height;
  const cv::Rect2f scaled(box.x * sx, box.y * sy, box.width * sx, box.height * sy);
  const cv::Rect2f clipped =
      scaled & cv::Rect2f(0, 0, static_cast<float>(width), static_cast<float>(height));
  if (clipped.area() <= 0)
    return {0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height)};
  return clipped;
}

}  // namespace

std::string EigenModel::validate() const {
  if (width < 1 || height < 1) return "template size must be positive";
  if (templates < 1) return "the model has no templates";
  if (k < 0 || k > rank()) return "K must be in 0 … rank";
  const size_t n = static_cast<size_t>(pixels());
  if (basis.size() != static_cast<size_t>(k + 1) * n) return "basis size does not match K and N";
  if (cumulative_d.size() != singular_values.size() ||
      cumulative_energy.size() != singular_values.size())
    return "cumulative proportions do not match the rank";
  if (template_coefficients.size() != static_cast<size_t>(templates) * (k + 1))
    return "template coefficients do not match L and K";
  if (template_boxes.size() != static_cast<size_t>(templates) * 4)
    return "template boxes do not match L";
  for (size_t l = 0; l < template_boxes.size(); l += 4) {
    const float x = template_boxes[l], y = template_boxes[l + 1], w = template_boxes[l + 2],
                h = template_boxes[l + 3];
    if (!(x >= 0 && y >= 0 && w > 0 && h > 0 && x + w <= width + 1e-3f && y + h <= height + 1e-3f))
      return "template box " + std::to_string(l / 4) + " lies outside the template";
  }
  for (float v : basis)
    if (!std::isfinite(v)) return "basis holds a non-finite value";
  return {};
}

std::string TrainingOptions::validate() const {
  if (width < 2 || height < 2 || width > 4096 || height > 4096)
    return "template size must be 2 … 4096 pixels a side";
  if (k < 0) return "K must be ≥ 0";
  if (!(cumulative >= 0 && cumulative <= 1)) return "cumulative proportion must be in [0, 1]";
  return {};
}

cv::Mat normalise_template(const cv::Mat& gray, int width, int height) {
  cv::Mat resized;
  if (gray.cols == width && gray.rows == height)
    resized = gray;
  else
    cv::resize(gray, resized, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  cv::Mat t;
  resized.convertTo(t, CV_64F);
  t -= cv::mean(t)[0];
  const double norm = cv::norm(t);
  if (norm <= kFlatTemplateStd * std::sqrt(static_cast<double>(width) * height)) return {};
  return t / norm;
}

cv::Rect2f template_object_box(const cv::Mat& gray, int width, int height, int background_level) {
  cv::Mat resized;
  if (gray.cols == width && gray.rows == height)
    resized = gray;
  else
    cv::resize(gray, resized, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  const cv::Rect bright = cv::boundingRect(resized > background_level);
  if (bright.area() == 0)
    return {0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height)};
  return cv::Rect2f(bright);
}

TrainingResult train_eigen_model(const std::vector<cv::Mat>& templates,
                                 const TrainingOptions& options,
                                 const std::vector<cv::Rect2f>& object_boxes) {
  require_valid(options, "train_eigen_model");
  TrainingResult result;
  if (templates.empty()) {
    result.error = "no templates";
    return result;
  }
  if (!object_boxes.empty() && object_boxes.size() != templates.size()) {
    result.error = "object boxes do not match the templates";
    return result;
  }
  const int n = options.width * options.height;
  const int l_count = static_cast<int>(templates.size());
  Eigen::MatrixXd t(n, l_count);  // normalised templates t_l as columns
  std::vector<float> boxes;
  for (int l = 0; l < l_count; ++l) {
    if (templates[l].empty() || templates[l].type() != CV_8UC1) {
      result.error = "template " + std::to_string(l) + " is not an 8-bit grayscale image";
      return result;
    }
    cv::Mat norm = normalise_template(templates[l], options.width, options.height);
    if (norm.empty()) {
      result.error = "template " + std::to_string(l) + " is flat (one intensity)";
      return result;
    }
    t.col(l) = Eigen::Map<const Eigen::VectorXd>(norm.ptr<double>(), n);
    const cv::Rect2f box =
        object_boxes.empty()
            ? template_object_box(templates[l], options.width, options.height)
            : resized_box(object_boxes[l], templates[l].size(), options.width, options.height);
    boxes.insert(boxes.end(), {box.x, box.y, box.width, box.height});
  }
  const Eigen::VectorXd mean = t.rowwise().mean();
  const Eigen::MatrixXd q = t.colwise() - mean;  // Eq. 11: Q = (q_1 − q̄, …, q_L − q̄)

  // Snapshot method: QᵀQ = V D² Vᵀ, u_i = Q v_i / d_i.
  const Eigen::MatrixXd gram = q.transpose() * q;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
  const Eigen::VectorXd lambda = solver.eigenvalues().reverse();
  const Eigen::MatrixXd v = solver.eigenvectors().rowwise().reverse();
  std::vector<double> d;
  for (int i = 0; i < l_count; ++i) {
    const double di = std::sqrt(std::max(lambda(i), 0.0));
    if (i > 0 && di <= kRankTolerance * d.front()) break;
    if (i == 0 && di <= kRankTolerance) break;
    d.push_back(di);
  }
  const int rank = static_cast<int>(d.size());

  int k = options.k;
  if (options.cumulative > 0) {
    const double total = std::accumulate(d.begin(), d.end(), 0.0);
    double sum = 0;
    k = rank;
    for (int i = 0; i < rank; ++i) {
      sum += d[i];
      if (sum >= options.cumulative * total - 1e-12) {
        k = i + 1;
        break;
      }
    }
  }
  if (k > rank) {
    k = rank;
    result.k_clamped = true;
  }

  Eigen::MatrixXd u(n, k + 1);
  for (int i = 0; i < k; ++i) u.col(i + 1) = (q * v.col(i) / d[i]).normalized();
  // Eq. 12–13: u_0 = (q̄ − U'a_c)/‖q̄ − U'a_c‖ with a_c = U'ᵀq̄.
  Eigen::VectorXd u0 = mean;
  if (k > 0) u0 -= u.rightCols(k) * (u.rightCols(k).transpose() * mean);
  if (u0.norm() < 1e-12) {
    // The mean lies in span(U'): any unit vector orthogonal to U' serves; take the part of the
    // first template outside it (Eq. 12 leaves this degenerate case open).
    u0 = t.col(0);
    if (k > 0) u0 -= u.rightCols(k) * (u.rightCols(k).transpose() * u0);
  }
  u.col(0) = u0.normalized();

  EigenModel m;
  m.width = options.width;
  m.height = options.height;
  m.k = k;
  m.templates = l_count;
  m.singular_values = d;
  const double sum_d = std::accumulate(d.begin(), d.end(), 0.0);
  double sum_d2 = 0;
  for (double x : d) sum_d2 += x * x;
  double run_d = 0, run_d2 = 0;
  for (double x : d) {
    run_d += x;
    run_d2 += x * x;
    m.cumulative_d.push_back(run_d / sum_d);
    m.cumulative_energy.push_back(run_d2 / sum_d2);
  }
  m.basis.resize(static_cast<size_t>(k + 1) * n);
  for (int i = 0; i <= k; ++i)
    for (int p = 0; p < n; ++p)
      m.basis[static_cast<size_t>(i) * n + p] = static_cast<float>(u(p, i));
  const Eigen::MatrixXd coeff = u.transpose() * t;  // (K+1)×L
  m.template_coefficients.resize(static_cast<size_t>(l_count) * (k + 1));
  for (int l = 0; l < l_count; ++l)
    for (int i = 0; i <= k; ++i)
      m.template_coefficients[static_cast<size_t>(l) * (k + 1) + i] =
          static_cast<float>(coeff(i, l));
  m.template_boxes = std::move(boxes);
  result.model = std::move(m);
  return result;
}

std::vector<double> template_self_scores(const EigenModel& model, bool with_u0) {
  std::vector<double> scores(model.templates, 0.0);
  const int kk = model.k + 1;
  for (int l = 0; l < model.templates; ++l) {
    double s = 0;
    for (int i = with_u0 ? 0 : 1; i < kk; ++i) {
      const double c = model.template_coefficients[static_cast<size_t>(l) * kk + i];
      s += c * c;
    }
    scores[l] = s;
  }
  return scores;
}

ScoreSummary summarise_scores(std::vector<double> scores, double threshold) {
  ScoreSummary s;
  if (scores.empty()) return s;
  std::sort(scores.begin(), scores.end());
  auto quantile = [&](double q) {
    const double pos = q * (scores.size() - 1);
    const size_t lo = static_cast<size_t>(std::floor(pos));
    const size_t hi = std::min(lo + 1, scores.size() - 1);
    return scores[lo] + (pos - lo) * (scores[hi] - scores[lo]);
  };
  s.min = scores.front();
  s.max = scores.back();
  s.p10 = quantile(0.1);
  s.median = quantile(0.5);
  s.p90 = quantile(0.9);
  s.mean = std::accumulate(scores.begin(), scores.end(), 0.0) / scores.size();
  s.fraction_at_or_above =
      static_cast<double>(scores.end() -
                          std::lower_bound(scores.begin(), scores.end(), threshold)) /
      scores.size();
  return s;
}

cv::Mat reconstruct(const EigenModel& model, const cv::Mat& normalised_template) {
  OSR_CHECK(normalised_template.type() == CV_64F && normalised_template.isContinuous() &&
                normalised_template.total() == static_cast<size_t>(model.pixels()),
            "reconstruct: a normalised template (normalise_template) of the model's size");
  const Eigen::Map<const Eigen::VectorXd> t(normalised_template.ptr<double>(), model.pixels());
  Eigen::VectorXd r = Eigen::VectorXd::Zero(model.pixels());
  for (int i = 0; i <= model.k; ++i) {
    const Eigen::VectorXd ui = eigen_row(model, i).cast<double>();
    r += ui.dot(t) * ui;
  }
  cv::Mat out(model.height, model.width, CV_64F);
  std::copy(r.data(), r.data() + model.pixels(), out.ptr<double>());
  return out;
}

}  // namespace osr::vision
