#include "osr/vision/litter_cnn.hpp"

#include <dlib/dnn.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <variant>

#include "osr/core/error.hpp"

// OpenBLAS's own call, present when Debian's libblas.so.3 is OpenBLAS (libopenblas0-pthread),
// absent with the reference BLAS (weak: then null).
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace osr::vision {

std::string LitterCnnOptions::validate() const {
  if (width != 8 && width != 16) return "width must be 8 or 16";
  if (epochs < 1) return "epochs must be >= 1";
  if (batch < 1) return "batch must be >= 1";
  if (!(learning_rate > 0 && learning_rate < 1)) return "learning_rate must lie in (0, 1)";
  return {};
}

namespace {

using Crop = dlib::matrix<dlib::rgb_pixel>;

// The cascade scores a frame's boxes on every core already: a multithreaded BLAS under each
// would put twice as many busy threads as cores (measured: 62 against 38 ms a frame). Training
// runs on one thread of ours, so there BLAS may use them all.
void set_blas_threads(int n) {
  if (openblas_set_num_threads) openblas_set_num_threads(n);
}

// No batch normalisation: the same network trains and infers, and a crop is scored alone.
// clang-format off
template <long W>
using NetOfWidth = dlib::loss_multiclass_log<
    dlib::fc<4, dlib::relu<dlib::fc<64,
    dlib::max_pool<2, 2, 2, 2, dlib::relu<dlib::con<4 * W, 3, 3, 1, 1,
    dlib::max_pool<2, 2, 2, 2, dlib::relu<dlib::con<2 * W, 3, 3, 1, 1,
    dlib::max_pool<2, 2, 2, 2, dlib::relu<dlib::con<W, 3, 3, 1, 1,
    dlib::input_rgb_image>>>>>>>>>>>>>;
// clang-format on
using Net = std::variant<NetOfWidth<8>, NetOfWidth<16>>;

Net net_of_width(int width) {
  if (width == 16) return NetOfWidth<16>();
  return NetOfWidth<8>();
}

Crop to_crop(const float* v, bool mirror) {
  Crop c(LitterCnn::kSide, LitterCnn::kSide);
  for (int y = 0; y < LitterCnn::kSide; ++y)
    for (int x = 0; x < LitterCnn::kSide; ++x) {
      const float* p = v + 3 * (y * LitterCnn::kSide + (mirror ? LitterCnn::kSide - 1 - x : x));
      c(y, x) = dlib::rgb_pixel(static_cast<unsigned char>(p[2]), static_cast<unsigned char>(p[1]),
                                static_cast<unsigned char>(p[0]));
    }
  return c;
}

}  // namespace

struct LitterCnn::Impl {
  Net net;
  bool trained = false;
  // A forward pass writes the layers' outputs, so each thread scoring at once takes a copy of
  // its own from this pool.
  mutable std::mutex pool_mutex;
  mutable std::vector<std::unique_ptr<Net>> pool;
};

LitterCnn::LitterCnn() : impl_(std::make_unique<Impl>()) {}
LitterCnn::~LitterCnn() = default;
LitterCnn::LitterCnn(LitterCnn&&) noexcept = default;
LitterCnn& LitterCnn::operator=(LitterCnn&&) noexcept = default;

void LitterCnn::crop_values(const cv::Mat& crop_bgr, float* pixels) {
  OSR_CHECK(crop_bgr.type() == CV_8UC3 && crop_bgr.rows == kSide && crop_bgr.cols == kSide,
            "LitterCnn::crop_values: a 32×32 BGR 8-bit crop");
  for (int y = 0; y < kSide; ++y) {
    const cv::Vec3b* row = crop_bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < kSide; ++x)
      for (int c = 0; c < 3; ++c) *pixels++ = row[x][c];
  }
}

namespace {

template <typename N>
void train_net(N& net, const cv::Mat& crops, const std::vector<int>& labels,
               const LitterCnnOptions& o) {
  dlib::dnn_trainer<N, dlib::adam> trainer(net, dlib::adam(0.0005, 0.9, 0.999));
  trainer.set_learning_rate(o.learning_rate);
  // The schedule is ours (a tenth for the last quarter), not the trainer's plateau test.
  trainer.set_iterations_without_progress_threshold(1000000000);
  trainer.set_learning_rate_shrink_factor(1);
  std::mt19937_64 rng(o.seed);
  std::bernoulli_distribution mirror(0.5);
  std::vector<int> order(labels.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<Crop> x;
  std::vector<unsigned long> y;
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    if (epoch == o.epochs - std::max(1, o.epochs / 4) && o.epochs > 1)
      trainer.set_learning_rate(o.learning_rate / 10);
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t start = 0; start < order.size(); start += static_cast<size_t>(o.batch)) {
      x.clear();
      y.clear();
      for (size_t k = start; k < std::min(order.size(), start + static_cast<size_t>(o.batch));
           ++k) {
        x.push_back(to_crop(crops.ptr<float>(order[k]), mirror(rng)));
        y.push_back(static_cast<unsigned long>(labels[static_cast<size_t>(order[k])]));
      }
      trainer.train_one_step(x, y);
    }
  }
  trainer.get_net();  // waits for the trainer's thread
  net.clean();
}

}  // namespace

LitterCnn LitterCnn::train(const cv::Mat& crops, const std::vector<int>& labels,
                           const LitterCnnOptions& o) {
  require_valid(o, "LitterCnn::train");
  OSR_CHECK(crops.type() == CV_32F && crops.cols == kPixelValues &&
                crops.rows == static_cast<int>(labels.size()) && crops.rows > 0,
            "LitterCnn::train: one CV_32F row of 32×32×3 values per label");
  for (int label : labels) OSR_CHECK(label >= 0 && label < 4, "LitterCnn::train: labels 0 … 3");
  LitterCnn out;
  out.impl_->net = net_of_width(o.width);
  set_blas_threads(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  std::visit([&](auto& net) { train_net(net, crops, labels, o); }, out.impl_->net);
  set_blas_threads(1);
  out.impl_->trained = true;
  return out;
}

bool LitterCnn::trained() const { return impl_->trained; }

std::array<double, 4> LitterCnn::probabilities(const float* pixels) const {
  OSR_CHECK(trained(), "LitterCnn::probabilities: the network is not trained");
  static std::once_flag one_thread;
  std::call_once(one_thread, [] { set_blas_threads(1); });
  std::unique_ptr<Net> net;
  {
    std::lock_guard<std::mutex> lock(impl_->pool_mutex);
    if (!impl_->pool.empty()) {
      net = std::move(impl_->pool.back());
      impl_->pool.pop_back();
    }
  }
  if (!net) net = std::make_unique<Net>(impl_->net);
  const float* z =
      std::visit([&](auto& n) { return n.subnet()(to_crop(pixels, false)).host(); }, *net);
  std::array<double, 4> p{};
  const double top = *std::max_element(z, z + 4);
  double sum = 0;
  for (int k = 0; k < 4; ++k) sum += p[static_cast<size_t>(k)] = std::exp(z[k] - top);
  for (double& v : p) v /= sum;
  std::lock_guard<std::mutex> lock(impl_->pool_mutex);
  impl_->pool.push_back(std::move(net));
  return p;
}

std::vector<std::uint8_t> LitterCnn::bytes() const {
  OSR_CHECK(trained(), "LitterCnn::bytes: the network is not trained");
  std::ostringstream s;
  Net copy = impl_->net;  // dlib serialises a non-const network
  std::visit([&](auto& n) { dlib::serialize(n, s); }, copy);
  const std::string text = s.str();
  return {text.begin(), text.end()};
}

int LitterCnn::width() const { return impl_->net.index() == 1 ? 16 : 8; }

LitterCnn LitterCnn::from_bytes(const std::vector<std::uint8_t>& bytes, int width) {
  LitterCnnOptions o;
  o.width = width;
  require_valid(o, "LitterCnn::from_bytes");
  LitterCnn out;
  out.impl_->net = net_of_width(width);
  try {
    std::istringstream s(std::string(bytes.begin(), bytes.end()));
    std::visit([&](auto& n) { dlib::deserialize(n, s); }, out.impl_->net);
    // dlib reads a layer's filter count from the stream, whatever the type says: check it.
    const long first = std::visit(
        [](auto& n) { return dlib::layer<12>(n).layer_details().num_filters(); }, out.impl_->net);
    if (first != width)
      throw std::runtime_error("the network's first layer has " + std::to_string(first) +
                               " filters, not " + std::to_string(width));
  } catch (const dlib::serialization_error& e) {
    throw std::runtime_error(std::string("unreadable network: ") + e.what());
  }
  out.impl_->trained = true;
  return out;
}

}  // namespace osr::vision
