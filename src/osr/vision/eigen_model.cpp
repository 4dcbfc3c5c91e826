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

namespace {

// The normalised templates t_l as the columns of an N×L matrix and their object boxes
// (x, y, w, h in template pixels, four floats each); `error` set (and the rest partial) when a
// template cannot be used.
struct NormalisedTemplates {
  Eigen::MatrixXd t;
  std::vector<float> boxes;
  std::string error;
};

// The singular values d_1 ≥ … ≥ d_rank of Q and the right singular vectors v_i (as columns,
// largest first) by the snapshot method.
struct SnapshotSvd {
  Eigen::MatrixXd v;
  std::vector<double> d;
};

// Why the template set cannot be trained on (empty: it can): no templates, or boxes that do
// not pair up with them.
std::string template_set_error(const std::vector<cv::Mat>& templates,
                               const std::vector<cv::Rect2f>& object_boxes) {
  if (templates.empty()) return "no templates";
  if (!object_boxes.empty() && object_boxes.size() != templates.size())
    return "object boxes do not match the templates";
  return {};
}

// Step 1: each template resized to width×height, zero mean, unit norm, and its object box in
// those pixels; stops at the first template that is not CV_8UC1 or is flat.
NormalisedTemplates normalise_templates(const std::vector<cv::Mat>& templates,
                                        const TrainingOptions& options,
                                        const std::vector<cv::Rect2f>& object_boxes) {
  const int n = options.width * options.height;
  const int l_count = static_cast<int>(templates.size());
  NormalisedTemplates out;
  out.t.resize(n, l_count);
  for (int l = 0; l < l_count; ++l) {
    if (templates[l].empty() || templates[l].type() != CV_8UC1) {
      out.error = "template " + std::to_string(l) + " is not an 8-bit grayscale image";
      return out;
    }
    cv::Mat norm = normalise_template(templates[l], options.width, options.height);
    if (norm.empty()) {
      out.error = "template " + std::to_string(l) + " is flat (one intensity)";
      return out;
    }
    out.t.col(l) = Eigen::Map<const Eigen::VectorXd>(norm.ptr<double>(), n);
    const cv::Rect2f box =
        object_boxes.empty()
            ? template_object_box(templates[l], options.width, options.height)
            : resized_box(object_boxes[l], templates[l].size(), options.width, options.height);
    out.boxes.insert(out.boxes.end(), {box.x, box.y, box.width, box.height});
  }
  return out;
}

// Step 2, snapshot method: QᵀQ = V D² Vᵀ (L×L, never the N×N matrix); d_i below
// kRankTolerance·d_1 count as zero and end the list (the rank of Q).
SnapshotSvd snapshot_svd(const Eigen::MatrixXd& q) {
  const Eigen::MatrixXd gram = q.transpose() * q;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
  const Eigen::VectorXd lambda = solver.eigenvalues().reverse();
  SnapshotSvd out;
  out.v = solver.eigenvectors().rowwise().reverse();
  for (int i = 0; i < q.cols(); ++i) {
    const double di = std::sqrt(std::max(lambda(i), 0.0));
    if (i > 0 && di <= kRankTolerance * out.d.front()) break;
    if (i == 0 && di <= kRankTolerance) break;
    out.d.push_back(di);
  }
  return out;
}

// Step 3: K as asked, or, with options.cumulative > 0, the smallest K with μ(K) ≥ it (Eq. 15,
// sums of d); may exceed the rank (options.k), which the caller clamps.
int choose_k(const std::vector<double>& d, const TrainingOptions& options) {
  if (!(options.cumulative > 0)) return options.k;
  const int rank = static_cast<int>(d.size());
  const double total = std::accumulate(d.begin(), d.end(), 0.0);
  double sum = 0;
  for (int i = 0; i < rank; ++i) {
    sum += d[i];
    if (sum >= options.cumulative * total - 1e-12) return i + 1;
  }
  return rank;
}

// U = (u_0, u_1 … u_K) of Eq. 16 as N×(K+1) columns: u_i = Q v_i / d_i (Eq. 14) and u_0, the
// unit part of the mean q̄ orthogonal to u_1 … u_K (Eq. 12–13).
Eigen::MatrixXd eigen_basis(const Eigen::MatrixXd& q, const SnapshotSvd& svd, int k,
                            const Eigen::VectorXd& mean, const Eigen::MatrixXd& t) {
  Eigen::MatrixXd u(q.rows(), k + 1);
  for (int i = 0; i < k; ++i) u.col(i + 1) = (q * svd.v.col(i) / svd.d[i]).normalized();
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
  return u;
}

// μ(K) for every K in the chapter's form (sums of d, Eq. 15) and as energy (sums of d²).
void store_cumulative_proportions(const std::vector<double>& d, EigenModel& m) {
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
}

// The basis U row by row (u_i as a row of N floats) and each template's coefficients Uᵀt_l
// (K+1 floats per template).
void store_basis_and_coefficients(const Eigen::MatrixXd& u, const Eigen::MatrixXd& t,
                                  EigenModel& m) {
  const int n = static_cast<int>(u.rows());
  const int k = m.k;
  const int l_count = m.templates;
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
}

// The model file's content: sizes, K, L, d, μ(K), U and the template coefficients and boxes.
EigenModel assemble_model(const TrainingOptions& options, int k, const std::vector<double>& d,
                          const Eigen::MatrixXd& u, const Eigen::MatrixXd& t,
                          std::vector<float> boxes) {
  EigenModel m;
  m.width = options.width;
  m.height = options.height;
  m.k = k;
  m.templates = static_cast<int>(t.cols());
  m.singular_values = d;
  store_cumulative_proportions(d, m);
  store_basis_and_coefficients(u, t, m);
  m.template_boxes = std::move(boxes);
  return m;
}

}  // namespace

TrainingResult train_eigen_model(const std::vector<cv::Mat>& templates,
                                 const TrainingOptions& options,
                                 const std::vector<cv::Rect2f>& object_boxes) {
  require_valid(options, "train_eigen_model");
  TrainingResult result;
  result.error = template_set_error(templates, object_boxes);
  if (!result.error.empty()) return result;
  NormalisedTemplates normalised = normalise_templates(templates, options, object_boxes);
  if (!normalised.error.empty()) {
    result.error = std::move(normalised.error);
    return result;
  }
  const Eigen::MatrixXd& t = normalised.t;
  const Eigen::VectorXd mean = t.rowwise().mean();
  const Eigen::MatrixXd q = t.colwise() - mean;  // Eq. 11: Q = (q_1 − q̄, …, q_L − q̄)
  const SnapshotSvd svd = snapshot_svd(q);
  const int rank = static_cast<int>(svd.d.size());
  int k = choose_k(svd.d, options);
  if (k > rank) {
    k = rank;
    result.k_clamped = true;
  }
  const Eigen::MatrixXd u = eigen_basis(q, svd, k, mean, t);
  result.model = assemble_model(options, k, svd.d, u, t, std::move(normalised.boxes));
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
