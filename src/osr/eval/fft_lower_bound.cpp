#include "osr/eval/fft_lower_bound.hpp"

#include <algorithm>
#include <thread>

namespace osr::eval {

FftwLowerBound::FftwLowerBound(cv::Size size, int transforms, int threads, unsigned flags)
    : size_(size), transforms_(transforms), threads_(threads) {
  const std::size_t real_n = static_cast<std::size_t>(size.width) * size.height;
  spec_n_ = static_cast<std::size_t>(size.height) * (size.width / 2 + 1);
  in_ = static_cast<float*>(fftwf_malloc(sizeof(float) * real_n));
  spec_ = static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * spec_n_));
  for (int t = 0; t < threads; ++t) {
    scratch_.push_back(static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * spec_n_)));
    out_.push_back(static_cast<float*>(fftwf_malloc(sizeof(float) * real_n)));
  }
  forward_ = fftwf_plan_dft_r2c_2d(size.height, size.width, in_, spec_, flags);
  inverse_ = fftwf_plan_dft_c2r_2d(size.height, size.width, scratch_[0], out_[0], flags);
  std::fill(in_, in_ + real_n, 1.0f);
}

FftwLowerBound::~FftwLowerBound() {
  fftwf_destroy_plan(forward_);
  fftwf_destroy_plan(inverse_);
  fftwf_free(in_);
  fftwf_free(spec_);
  for (auto* p : scratch_) fftwf_free(p);
  for (auto* p : out_) fftwf_free(p);
}

void FftwLowerBound::run() {
  fftwf_execute(forward_);
  auto work = [this](int t) {
    for (int i = t; i < transforms_; i += threads_) {
      // c2r destroys its input: refill it, as the detector's spectrum product does.
      std::copy(&spec_[0][0], &spec_[0][0] + 2 * spec_n_, &scratch_[t][0][0]);
      fftwf_execute_dft_c2r(inverse_, scratch_[t], out_[t]);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads_; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& p : pool) p.join();
}

OpenCvLowerBound::OpenCvLowerBound(cv::Size size, int transforms, int threads)
    : transforms_(transforms), threads_(threads), in_(size, CV_32F, cv::Scalar(1)) {
  cv::dft(in_, spec_);
  for (int t = 0; t < threads; ++t) out_.emplace_back(size, CV_32F);
}

void OpenCvLowerBound::run() {
  cv::dft(in_, spec_);
  auto work = [this](int t) {
    for (int i = t; i < transforms_; i += threads_)
      cv::dft(spec_, out_[t], cv::DFT_INVERSE | cv::DFT_REAL_OUTPUT);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads_; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& p : pool) p.join();
}

}  // namespace osr::eval
