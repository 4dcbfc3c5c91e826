#include "osr/vision/litter_svm.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "osr/core/error.hpp"

namespace osr::vision {
namespace {

cv::Ptr<cv::ml::SVM> make_svm(const LitterSvmOptions& o, int columns) {
  auto svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(o.rbf ? cv::ml::SVM::RBF : cv::ml::SVM::LINEAR);
  svm->setC(o.c);
  if (o.rbf) svm->setGamma(o.gamma > 0 ? o.gamma : 1.0 / columns);
  // OpenCV's default stops after 1000 SMO steps, far short of convergence on 10⁴ rows;
  // libsvm's own tolerance instead.
  svm->setTermCriteria(
      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 1000000, 1e-3));
  return svm;
}

cv::Mat pick_rows(const cv::Mat& rows, const std::vector<int>& index) {
  cv::Mat out(static_cast<int>(index.size()), rows.cols, rows.type());
  for (size_t i = 0; i < index.size(); ++i) rows.row(index[i]).copyTo(out.row(static_cast<int>(i)));
  return out;
}

cv::Mat label_column(const std::vector<int>& labels) {
  return cv::Mat(labels, true).reshape(1, static_cast<int>(labels.size()));
}

}  // namespace

LitterSvm LitterSvm::train(const cv::Mat& rows, const std::vector<int>& labels,
                           const LitterSvmOptions& o) {
  OSR_CHECK(rows.type() == CV_32F && rows.rows == static_cast<int>(labels.size()),
            "LitterSvm::train: one CV_32F row per label");
  OSR_CHECK(o.c > 0 && o.gamma >= 0 && o.max_background >= 0 && o.held_out >= 0 && o.held_out < 1,
            "LitterSvm::train: C > 0, gamma >= 0, max_background >= 0, held_out in [0, 1)");
  LitterSvm s;
  // Standardised columns: the HOG bins and the colour cues weigh alike in the margin.
  cv::Mat square;
  cv::reduce(rows, s.mean_, 0, cv::REDUCE_AVG);
  cv::reduce(rows.mul(rows), square, 0, cv::REDUCE_AVG);
  s.inverse_spread_.create(1, rows.cols, CV_32F);
  for (int c = 0; c < rows.cols; ++c) {
    const double m = s.mean_.at<float>(c);
    const double spread = std::sqrt(std::max(0.0, square.at<float>(c) - m * m));
    s.inverse_spread_.at<float>(c) = spread > 1e-6 ? static_cast<float>(1 / spread) : 0.f;
  }
  const cv::Mat standard =
      (rows - cv::repeat(s.mean_, rows.rows, 1)).mul(cv::repeat(s.inverse_spread_, rows.rows, 1));

  // A held-out share of every row (before any background is dropped, so the logistic sees the
  // true mix), and the rest, with at most max_background background rows, for the SVMs.
  std::vector<int> order(labels.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(1);
  std::shuffle(order.begin(), order.end(), rng);
  const auto n_held = static_cast<size_t>(o.held_out * static_cast<double>(order.size()));
  std::vector<int> held(order.begin(), order.begin() + static_cast<long>(n_held)), fit;
  int background = 0;
  for (size_t i = n_held; i < order.size(); ++i) {
    const bool is_background = labels[static_cast<size_t>(order[i])] == 0;
    if (is_background && o.max_background > 0 && background >= o.max_background) continue;
    background += is_background;
    fit.push_back(order[i]);
  }
  std::vector<int> binary, kinds, litter_rows;
  for (int i : fit) {
    binary.push_back(labels[static_cast<size_t>(i)] > 0);
    if (labels[static_cast<size_t>(i)] > 0) {
      kinds.push_back(labels[static_cast<size_t>(i)]);
      litter_rows.push_back(i);
    }
  }
  OSR_CHECK(!kinds.empty() && kinds.size() < fit.size(),
            "LitterSvm::train: needs background and litter rows outside the held-out share");
  s.litter_ = make_svm(o, rows.cols);
  s.litter_->train(cv::ml::TrainData::create(pick_rows(standard, fit), cv::ml::ROW_SAMPLE,
                                             label_column(binary)));

  // Platt scaling on the held-out rows' decision values (the fitted rows' own would be
  // over-confident); with nothing held out, on the fitted rows.
  const std::vector<int>& calibrate = held.empty() ? fit : held;
  cv::Mat decisions;
  s.litter_->predict(pick_rows(standard, calibrate), decisions, cv::ml::StatModel::RAW_OUTPUT);
  std::vector<double> f;
  std::vector<bool> positive;
  for (size_t i = 0; i < calibrate.size(); ++i) {
    f.push_back(decisions.at<float>(static_cast<int>(i)));
    positive.push_back(labels[static_cast<size_t>(calibrate[i])] > 0);
  }
  s.platt_ = fit_platt_scaling(f, positive);

  if (std::set<int>(kinds.begin(), kinds.end()).size() == 1) {
    s.only_kind_ = kinds.front();
  } else {
    s.kind_ = make_svm(o, rows.cols);
    s.kind_->train(cv::ml::TrainData::create(pick_rows(standard, litter_rows), cv::ml::ROW_SAMPLE,
                                             label_column(kinds)));
  }
  return s;
}

bool LitterSvm::trained() const {
  return litter_ && litter_->isTrained() && (only_kind_ > 0 || (kind_ && kind_->isTrained()));
}

LitterSvmVerdict LitterSvm::classify(const cv::Mat& row) const {
  OSR_CHECK(trained() && row.type() == CV_32F && row.cols == mean_.cols,
            "LitterSvm::classify: a trained SVM and a feature row of its length");
  const cv::Mat standard = (row - mean_).mul(inverse_spread_);
  LitterSvmVerdict v;
  v.confidence =
      platt_.probability(litter_->predict(standard, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT));
  v.kind = only_kind_ > 0 ? only_kind_ : static_cast<int>(std::lround(kind_->predict(standard)));
  return v;
}

void LitterSvm::write(cv::FileStorage& fs) const {
  OSR_CHECK(trained(), "LitterSvm::write: the SVM is not trained");
  fs << "mean" << mean_ << "inverse_spread" << inverse_spread_ << "platt_a" << platt_.a << "platt_b"
     << platt_.b << "only_kind" << only_kind_;
  fs << "litter"
     << "{";
  litter_->write(fs);
  fs << "}";
  if (kind_) {
    fs << "kind"
       << "{";
    kind_->write(fs);
    fs << "}";
  }
}

std::string LitterSvm::without_uncompressed_vectors(const std::string& yaml) {
  // OpenCV's block YAML: a key's value runs until a line indented no deeper than the key.
  std::istringstream in(yaml);
  std::string out, line;
  size_t skip_deeper_than = std::string::npos;
  while (std::getline(in, line)) {
    const size_t indent = line.find_first_not_of(' ');
    if (skip_deeper_than != std::string::npos && indent != std::string::npos &&
        indent > skip_deeper_than)
      continue;
    skip_deeper_than = std::string::npos;
    if (indent != std::string::npos && line.compare(indent, 13, "uncompressed_") == 0) {
      skip_deeper_than = indent;
      continue;
    }
    out += line;
    out += '\n';
  }
  return out;
}

LitterSvm LitterSvm::read(const cv::FileNode& node) {
  LitterSvm s;
  node["mean"] >> s.mean_;
  node["inverse_spread"] >> s.inverse_spread_;
  node["platt_a"] >> s.platt_.a;
  node["platt_b"] >> s.platt_.b;
  node["only_kind"] >> s.only_kind_;
  if (s.mean_.empty() || s.mean_.type() != CV_32F || s.mean_.size() != s.inverse_spread_.size())
    throw std::runtime_error("the SVM's standardisation is missing or malformed");
  auto read_svm = [](const cv::FileNode& n) {
    if (n.empty()) return cv::Ptr<cv::ml::SVM>();
    auto svm = cv::ml::SVM::create();
    svm->read(n);
    return svm;
  };
  s.litter_ = read_svm(node["litter"]);
  s.kind_ = read_svm(node["kind"]);
  if (!s.trained()) throw std::runtime_error("the SVM is not trained");
  return s;
}

}  // namespace osr::vision
