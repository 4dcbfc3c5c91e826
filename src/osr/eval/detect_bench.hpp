#pragma once
// `osr bench detect`: the eigenspace detector (single scale, pyramid, FFTW ESTIMATE and
// MEASURE plans, one thread) beside brute-force matchTemplate over all L templates and the FFT
// lower bound (FFTW and OpenCV dft), on the same 640×480 frames in one run; and how well R
// ranks positions as the brute force's max NCC does.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "osr/eval/bench_report.hpp"

namespace osr::eval {

inline const cv::Size kBenchFrame(640, 480);

struct DetectBenchOptions {
  int k = 20;                    // K of the model trained on the templates
  int threads = 2;               // detector threads
  int runs = 7;                  // timed runs per case
  bool synthetic_frames = true;  // reported as figure frames_synthetic
  std::string validate() const;
};

// `frames` synthetic 640×480 frames: the synthetic ground with three templates pasted at
// scales 1, 1.3 and 0.8 (seeded, the same frames every run).
std::vector<cv::Mat> synthetic_bench_frames(const std::vector<cv::Mat>& templates, int frames);

// Trains a model on `templates` and times every case on `frames` (each kBenchFrame). Throws
// InvalidOptions on invalid options, templates that do not train or frames of another size.
BenchReport bench_detect(const std::vector<cv::Mat>& templates, const std::vector<cv::Mat>& frames,
                         const DetectBenchOptions& options);

}  // namespace osr::eval
