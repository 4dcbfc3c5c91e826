#pragma once
// The FFT lower bound of the eigenspace detector (`osr bench detect`): the transforms the
// detector cannot avoid — one forward and K+1 inverse real transforms of the frame size, the
// inverses spread over the threads as the detector spreads them — with nothing else. The
// detector's time over this is its overhead.

#include <fftw3.h>

#include <cstddef>
#include <opencv2/core.hpp>
#include <vector>

namespace osr::eval {

// With single-precision FFTW and the planner flags of the detector it bounds.
class FftwLowerBound {
 public:
  FftwLowerBound(cv::Size size, int transforms, int threads, unsigned flags);
  ~FftwLowerBound();
  FftwLowerBound(const FftwLowerBound&) = delete;
  FftwLowerBound& operator=(const FftwLowerBound&) = delete;

  // One forward and `transforms` inverse transforms.
  void run();

 private:
  cv::Size size_;
  int transforms_, threads_;
  std::size_t spec_n_ = 0;
  float* in_ = nullptr;
  fftwf_complex* spec_ = nullptr;
  std::vector<fftwf_complex*> scratch_;
  std::vector<float*> out_;
  fftwf_plan forward_ = nullptr, inverse_ = nullptr;
};

// The same work with OpenCV's dft (CCS-packed real transforms), for the choice of FFT library.
class OpenCvLowerBound {
 public:
  OpenCvLowerBound(cv::Size size, int transforms, int threads);
  void run();

 private:
  int transforms_, threads_;
  cv::Mat in_, spec_;
  std::vector<cv::Mat> out_;
};

}  // namespace osr::eval
