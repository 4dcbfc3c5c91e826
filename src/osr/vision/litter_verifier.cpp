#include "osr/vision/litter_verifier.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>
#include <opencv2/objdetect.hpp>
#include <stdexcept>

#include "osr/core/error.hpp"
#include "osr/vision/litter_cnn.hpp"
#include "osr/vision/litter_svm.hpp"

namespace osr::vision {

const char* to_string(LitterKind k) {
  switch (k) {
    case LitterKind::kBottleLying:
      return "bottle_lying";
    case LitterKind::kBottleStanding:
      return "bottle_standing";
    case LitterKind::kCan:
      return "can";
    default:
      return "background";
  }
}

std::string VerifierOptions::validate() const {
  if (crop_size < 16 || crop_size % 8 != 0) return "crop_size must be a multiple of 8, >= 16";
  if (!(context >= 0 && context <= 2)) return "context must lie in [0, 2]";
  if (trees < 1) return "trees must be >= 1";
  if (max_depth < 1) return "max_depth must be >= 1";
  if (min_sample_count < 1) return "min_sample_count must be >= 1";
  if (classifier != "rtrees" && classifier != "svm" && classifier != "svm_rbf" &&
      classifier != "rtrees_cnn")
    return "classifier must be rtrees, svm, svm_rbf or rtrees_cnn";
  if (!(svm_c >= 0)) return "svm_c must be >= 0 (0: the default for the kernel)";
  if (!(svm_gamma >= 0)) return "svm_gamma must be >= 0";
  if (svm_max_background < 0) return "svm_max_background must be >= 0";
  if (!(cnn_gate >= 0 && cnn_gate <= 1)) return "cnn_gate must lie in [0, 1]";
  if (!(cnn_weight >= 0 && cnn_weight <= 1)) return "cnn_weight must lie in [0, 1]";
  if (cnn_epochs < 1) return "cnn_epochs must be >= 1";
  if (cnn_width != 8 && cnn_width != 16) return "cnn_width must be 8 or 16";
  return {};
}

namespace {

constexpr int kExtraFeatures = 9;  // Lab contrast (3), Lab spread (3), log aspect, log size, row

cv::HOGDescriptor hog_for(int size) {
  return cv::HOGDescriptor(cv::Size(size, size), cv::Size(16, 16), cv::Size(8, 8), cv::Size(8, 8),
                           9);
}

bool uses_svm(const VerifierOptions& o) {
  return o.classifier == "svm" || o.classifier == "svm_rbf";
}
bool uses_cnn(const VerifierOptions& o) { return o.classifier == "rtrees_cnn"; }

LitterSvmOptions svm_options(const VerifierOptions& o) {
  LitterSvmOptions s;
  s.rbf = o.classifier == "svm_rbf";
  s.c = o.svm_c > 0 ? o.svm_c : s.rbf ? 3.0 : 0.1;  // docs/vision.md "Why RTrees"
  s.gamma = o.svm_gamma;
  s.max_background = o.svm_max_background;
  return s;
}

// The box grown by `share` of its size on each side, clipped to the frame.
cv::Rect grown_box(const cv::Rect& box, double share, const cv::Rect& frame) {
  const int px = static_cast<int>(std::lround(share * box.width));
  const int py = static_cast<int>(std::lround(share * box.height));
  return cv::Rect(box.x - px, box.y - py, box.width + 2 * px, box.height + 2 * py) & frame;
}

}  // namespace

struct LitterVerifier::Impl {
  VerifierOptions options;
  cv::Ptr<cv::ml::RTrees> forest;  // classifier rtrees
  LitterSvm svm;                   // svm, svm_rbf
  LitterCnn cnn;                   // rtrees_cnn, beside the forest
};

LitterVerifier::LitterVerifier() : impl_(std::make_unique<Impl>()) {}
LitterVerifier::~LitterVerifier() = default;
LitterVerifier::LitterVerifier(LitterVerifier&&) noexcept = default;
LitterVerifier& LitterVerifier::operator=(LitterVerifier&&) noexcept = default;

int LitterVerifier::descriptor_length(const VerifierOptions& o) {
  const int hog = static_cast<int>(hog_for(o.crop_size).getDescriptorSize());
  return hog * (o.chroma_hog ? 2 : 1) + kExtraFeatures;
}

int LitterVerifier::feature_length(const VerifierOptions& o) {
  return descriptor_length(o) + (uses_cnn(o) ? LitterCnn::kPixelValues : 0);
}

cv::Mat LitterVerifier::descriptor(const cv::Mat& bgr, const cv::Rect& box,
                                   const VerifierOptions& o) {
  VerifierOptions forest = o;  // the forest's row is the descriptor
  if (uses_cnn(o)) forest.classifier = "rtrees";
  return features(bgr, box, forest);
}

cv::Mat LitterVerifier::features(const cv::Mat& bgr, const cv::Rect& box,
                                 const VerifierOptions& o) {
  OSR_CHECK(bgr.type() == CV_8UC3, "LitterVerifier::features: a BGR 8-bit frame");
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  const cv::Rect inner = box & frame;
  OSR_CHECK(inner.area() > 0, "LitterVerifier::features: the box must overlap the frame");
  const cv::Rect outer = grown_box(box, o.context, frame);
  cv::Mat crop, gray;
  cv::resize(bgr(outer), crop, cv::Size(o.crop_size, o.crop_size), 0, 0, cv::INTER_AREA);
  cv::cvtColor(crop, gray, cv::COLOR_BGR2GRAY);
  const cv::HOGDescriptor hog_of_crop = hog_for(o.crop_size);
  std::vector<float> hog, more;
  hog_of_crop.compute(gray, hog);
  if (o.chroma_hog) {
    cv::Mat lab, chroma(crop.size(), CV_8UC1);
    cv::cvtColor(crop, lab, cv::COLOR_BGR2Lab);
    for (int y = 0; y < lab.rows; ++y)
      for (int x = 0; x < lab.cols; ++x) {
        const cv::Vec3b p = lab.at<cv::Vec3b>(y, x);
        const double da = p[1] - 128.0, db = p[2] - 128.0;
        chroma.at<uchar>(y, x) = cv::saturate_cast<uchar>(2 * std::sqrt(da * da + db * db));
      }
    hog_of_crop.compute(chroma, more);
    hog.insert(hog.end(), more.begin(), more.end());
  }
  // Colour of the box against the ring of context around it.
  cv::Mat lab;
  cv::cvtColor(bgr(outer), lab, cv::COLOR_BGR2Lab);
  cv::Mat ring(outer.size(), CV_8UC1, cv::Scalar(255));
  ring(cv::Rect(inner.x - outer.x, inner.y - outer.y, inner.width, inner.height)).setTo(0);
  cv::Scalar in_mean, in_std;
  cv::meanStdDev(lab(cv::Rect(inner.x - outer.x, inner.y - outer.y, inner.width, inner.height)),
                 in_mean, in_std);
  const cv::Scalar ring_mean = cv::countNonZero(ring) > 0 ? cv::mean(lab, ring) : in_mean;
  cv::Mat row(1, feature_length(o), CV_32F);
  std::copy(hog.begin(), hog.end(), row.ptr<float>());
  float* extra = row.ptr<float>() + hog.size();
  for (int c = 0; c < 3; ++c) {
    extra[c] = static_cast<float>((in_mean[c] - ring_mean[c]) / 255.0);
    extra[3 + c] = static_cast<float>(in_std[c] / 255.0);
  }
  extra[6] = static_cast<float>(std::log(static_cast<double>(box.width) / box.height));
  extra[7] = static_cast<float>(std::log(std::sqrt(static_cast<double>(box.area())) / bgr.cols));
  extra[8] = static_cast<float>((box.y + box.height) / static_cast<double>(bgr.rows));
  if (uses_cnn(o)) {
    cv::Mat pixels = crop;
    if (crop.rows != LitterCnn::kSide)
      cv::resize(bgr(outer), pixels, cv::Size(LitterCnn::kSide, LitterCnn::kSide), 0, 0,
                 cv::INTER_AREA);
    LitterCnn::crop_values(pixels, extra + kExtraFeatures);
  }
  return row;
}

LitterVerifier LitterVerifier::train(const cv::Mat& features, const std::vector<int>& labels,
                                     const VerifierOptions& o) {
  require_valid(o, "LitterVerifier::train");
  OSR_CHECK(features.type() == CV_32F && features.rows == static_cast<int>(labels.size()) &&
                features.cols == feature_length(o),
            "LitterVerifier::train: one feature row of the options' length per label");
  OSR_CHECK(std::count(labels.begin(), labels.end(), 0) > 0 &&
                std::count(labels.begin(), labels.end(), 0) < static_cast<long>(labels.size()),
            "LitterVerifier::train: needs background and litter samples");
  LitterVerifier v;
  v.impl_->options = o;
  if (uses_svm(o)) {
    v.impl_->svm = LitterSvm::train(features, labels, svm_options(o));
    return v;
  }
  const int d = descriptor_length(o);
  if (uses_cnn(o)) {
    LitterCnnOptions c;
    c.epochs = o.cnn_epochs;
    c.width = o.cnn_width;
    v.impl_->cnn = LitterCnn::train(features.colRange(d, features.cols), labels, c);  // in place
  }
  auto forest = cv::ml::RTrees::create();
  forest->setMaxDepth(o.max_depth);
  forest->setMinSampleCount(o.min_sample_count);
  forest->setCalculateVarImportance(false);
  forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, o.trees, 0));
  cv::Mat response(static_cast<int>(labels.size()), 1, CV_32S);
  for (size_t i = 0; i < labels.size(); ++i) response.at<int>(static_cast<int>(i)) = labels[i];
  forest->train(
      cv::ml::TrainData::create(features.cols == d ? features : features.colRange(0, d).clone(),
                                cv::ml::ROW_SAMPLE, response));
  v.impl_->forest = forest;
  return v;
}

bool LitterVerifier::trained() const {
  if (uses_svm(impl_->options)) return impl_->svm.trained();
  return impl_->forest && impl_->forest->isTrained() &&
         (!uses_cnn(impl_->options) || impl_->cnn.trained());
}
const VerifierOptions& LitterVerifier::options() const { return impl_->options; }

void LitterVerifier::set_cnn_blend(double cnn_gate, double cnn_weight) {
  VerifierOptions o = impl_->options;
  o.cnn_gate = cnn_gate;
  o.cnn_weight = cnn_weight;
  require_valid(o, "LitterVerifier::set_cnn_blend");
  impl_->options = o;
}

Verdict LitterVerifier::classify_features(const cv::Mat& row) const {
  OSR_CHECK(trained(), "LitterVerifier::classify: the verifier is not trained");
  if (uses_svm(impl_->options)) {
    const LitterSvmVerdict s = impl_->svm.classify(row);
    return {static_cast<LitterKind>(s.kind), s.confidence};
  }
  const VerifierOptions& o = impl_->options;
  OSR_CHECK(row.type() == CV_32F && row.rows == 1 && row.cols == feature_length(o),
            "LitterVerifier::classify: a CV_32F row of the options' feature length");
  const int d = descriptor_length(o);
  cv::Mat votes;
  impl_->forest->getVotes(row.cols == d ? row : row.colRange(0, d), votes, 0);
  // Row 0 holds the class labels, row 1 the votes for each.
  std::array<double, kLitterLabels> share{};
  double total = 0;
  for (int c = 0; c < votes.cols; ++c) {
    const int label = votes.at<int>(0, c);
    if (label < 0 || label >= kLitterLabels) continue;
    share[static_cast<size_t>(label)] = votes.at<int>(1, c);
    total += votes.at<int>(1, c);
  }
  for (double& s : share) s = total > 0 ? s / total : 0;
  if (uses_cnn(o) && 1 - share[0] >= o.cnn_gate) {
    const std::array<double, 4> p = impl_->cnn.probabilities(row.ptr<float>() + d);
    for (size_t k = 0; k < share.size(); ++k)
      share[k] = (1 - o.cnn_weight) * share[k] + o.cnn_weight * p[k];
  }
  Verdict v;
  double best = -1;
  for (int label = 1; label < kLitterLabels; ++label) {
    v.confidence += share[static_cast<size_t>(label)];
    if (share[static_cast<size_t>(label)] > best) {
      best = share[static_cast<size_t>(label)];
      v.kind = static_cast<LitterKind>(label);
    }
  }
  return v;
}

Verdict LitterVerifier::classify(const cv::Mat& bgr, const cv::Rect& box) const {
  return classify_features(features(bgr, box, impl_->options));
}

std::string LitterVerifier::serialise() const {
  OSR_CHECK(trained(), "LitterVerifier::serialise: the verifier is not trained");
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << (uses_svm(impl_->options) ? "svm" : "forest") << "{";
  if (uses_svm(impl_->options))
    impl_->svm.write(fs);
  else
    impl_->forest->write(fs);
  fs << "}";
  if (uses_cnn(impl_->options)) fs << "cnn" << cv::Mat(impl_->cnn.bytes(), true);
  const std::string text = fs.releaseAndGetString();
  return uses_svm(impl_->options) ? LitterSvm::without_uncompressed_vectors(text) : text;
}

LitterVerifier LitterVerifier::deserialise(const std::string& text, const VerifierOptions& o) {
  require_valid(o, "LitterVerifier::deserialise");
  LitterVerifier v;
  v.impl_->options = o;
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (uses_svm(o)) {
      const cv::FileNode svm = fs["svm"];
      if (svm.empty()) throw std::runtime_error("no SVM in the verifier text");
      v.impl_->svm = LitterSvm::read(svm);
      return v;
    }
    const cv::FileNode node = fs["forest"];
    if (node.empty()) throw std::runtime_error("no forest in the verifier text");
    auto forest = cv::ml::RTrees::create();
    forest->read(node);
    if (!forest->isTrained()) throw std::runtime_error("the forest is not trained");
    v.impl_->forest = forest;
    if (uses_cnn(o)) {
      cv::Mat bytes;
      fs["cnn"] >> bytes;
      if (bytes.empty() || bytes.type() != CV_8UC1)
        throw std::runtime_error("no CNN in the verifier text");
      v.impl_->cnn = LitterCnn::from_bytes(
          std::vector<std::uint8_t>(bytes.begin<uchar>(), bytes.end<uchar>()), o.cnn_width);
    }
  } catch (const cv::Exception& e) {
    throw std::runtime_error(std::string(uses_svm(o) ? "unreadable SVM: " : "unreadable forest: ") +
                             e.what());
  }
  return v;
}

}  // namespace osr::vision
