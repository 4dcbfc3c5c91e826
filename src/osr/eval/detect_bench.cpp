#include "osr/eval/detect_bench.hpp"

#include <fftw3.h>

#include <chrono>
#include <opencv2/imgproc.hpp>
#include <random>

#include "osr/core/error.hpp"
#include "osr/eval/fft_lower_bound.hpp"
#include "osr/eval/peak_memory.hpp"
#include "osr/eval/rank_correlation.hpp"
#include "osr/synthetic/synthetic_bottles.hpp"
#include "osr/vision/eigen_model.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::eval {

std::string DetectBenchOptions::validate() const {
  if (k < 1) return "k must be >= 1";
  if (threads < 1) return "threads must be >= 1";
  if (runs < 3) return "runs must be >= 3";
  return {};
}

std::vector<cv::Mat> synthetic_bench_frames(const std::vector<cv::Mat>& tpl, int frames) {
  OSR_CHECK(!tpl.empty(), "synthetic_bench_frames: no templates");
  std::vector<cv::Mat> out;
  std::mt19937_64 rng(42);
  for (int i = 0; i < frames; ++i) {
    cv::Mat f = synthetic::synthetic_ground(kBenchFrame, rng);
    synthetic::paste_template(f, tpl[(7 * i) % tpl.size()], {60 + 40 * i, 300}, 1.0, false);
    synthetic::paste_template(f, tpl[(7 * i + 100) % tpl.size()], {380, 40 + 20 * i}, 1.3, false);
    synthetic::paste_template(f, tpl[(7 * i + 200) % tpl.size()], {250, 120}, 0.8, false);
    out.push_back(f);
  }
  return out;
}

namespace {

// Case (a): brute-force matchTemplate (NCC) with all L templates at the model's size, keeping
// the best NCC at every position.
class BruteForce {
 public:
  BruteForce(const std::vector<cv::Mat>& templates, const vision::EigenModel& model)
      : size_(model.width, model.height) {
    for (const auto& m : templates) {
      cv::Mat r;
      cv::resize(m, r, size_, 0, 0, cv::INTER_AREA);
      templates_.push_back(r);
    }
  }
  // The max NCC over the templates at every valid position of `frame`.
  const cv::Mat& run(const cv::Mat& frame) {
    best_.create(frame.rows - size_.height + 1, frame.cols - size_.width + 1, CV_32F);
    best_.setTo(-1);
    for (const cv::Mat& m : templates_) {
      cv::matchTemplate(frame, m, ncc_, cv::TM_CCOEFF_NORMED);
      cv::max(best_, ncc_, best_);
    }
    return best_;
  }

 private:
  cv::Size size_;
  std::vector<cv::Mat> templates_;
  cv::Mat ncc_, best_;
};

// How well R agrees with the brute force's max NCC, at every valid position of every frame
// (mostly ground texture) and near the bottles (max NCC ≥ 0.5); means over the frames.
void add_rank_figures(BenchReport& report, const std::vector<cv::Mat>& frames,
                      vision::SubspaceDetector& detector, BruteForce& brute) {
  double rank_all = 0, rank_near = 0;
  std::size_t near_positions = 0, positions = 0;
  for (const cv::Mat& frame : frames) {
    const cv::Mat& best = brute.run(frame);
    detector.detect(frame);
    const cv::Mat& r = detector.score_map(0);
    std::vector<float> rv(r.begin<float>(), r.end<float>());
    std::vector<float> nv(best.begin<float>(), best.end<float>());
    std::vector<float> rv_near, nv_near;
    for (std::size_t i = 0; i < nv.size(); ++i)
      if (nv[i] >= 0.5f) {
        rv_near.push_back(rv[i]);
        nv_near.push_back(nv[i]);
      }
    rank_all += rank_correlation(rv, nv) / frames.size();
    rank_near += rank_correlation(rv_near, nv_near) / frames.size();
    near_positions += rv_near.size();
    positions += rv.size();
  }
  report.add_figure("rank_correlation_R_vs_max_ncc", rank_all);
  report.add_figure("rank_correlation_R_vs_max_ncc_where_ncc_ge_0.5", rank_near);
  report.add_figure("positions_where_ncc_ge_0.5", static_cast<double>(near_positions));
  report.add_figure("positions", static_cast<double>(positions));
}

}  // namespace

BenchReport bench_detect(const std::vector<cv::Mat>& templates, const std::vector<cv::Mat>& frames,
                         const DetectBenchOptions& o) {
  require_valid(o, "bench_detect");
  if (frames.empty()) throw InvalidOptions("bench_detect: no frames");
  for (const cv::Mat& f : frames)
    if (f.size() != kBenchFrame) throw InvalidOptions("bench_detect: frames must be 640×480");
  const cv::Size kFrame = kBenchFrame;
  vision::TrainingOptions t;
  t.k = o.k;
  const auto trained = vision::train_eigen_model(templates, t);
  if (!trained.model) throw InvalidOptions("bench_detect: " + trained.error);
  const vision::EigenModel& model = *trained.model;
  BruteForce brute(templates, model);
  using Clock = std::chrono::steady_clock;
  vision::DetectorOptions single;
  single.scales = {1.0};
  single.threads = o.threads;
  vision::DetectorOptions pyramid;
  pyramid.threads = o.threads;
  auto t0 = Clock::now();
  vision::SubspaceDetector det_single(model, kFrame, single);
  auto t1 = Clock::now();
  vision::SubspaceDetector det_pyramid(model, kFrame, pyramid);
  auto t2 = Clock::now();
  vision::DetectorOptions one_thread = single;
  one_thread.threads = 1;
  vision::SubspaceDetector det_one(model, kFrame, one_thread);
  // (c) with the same planner flags as the detector it bounds. Every ESTIMATE plan is made
  // before any MEASURE plan: FFTW's planner reuses the wisdom MEASURE leaves, even for ESTIMATE.
  FftwLowerBound fftw(kFrame, model.k + 1, o.threads, FFTW_ESTIMATE);  // 1 forward + K+1 inverse
  auto t3 = Clock::now();
  vision::DetectorOptions measured = single;
  measured.measure_plans = true;
  vision::SubspaceDetector det_measure(model, kFrame, measured);
  auto t4 = Clock::now();
  FftwLowerBound fftw_measure(kFrame, model.k + 1, o.threads, FFTW_MEASURE);
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };

  eval::BenchOptions bo;
  bo.runs = o.runs;
  eval::BenchReport report("detect", bo);
  std::size_t frame_i = 0;
  auto next_frame = [&]() -> const cv::Mat& { return frames[frame_i++ % frames.size()]; };
  report.time_case("subspace_single_scale", [&] { det_single.detect(next_frame()); });
  report.time_case("subspace_single_scale_fftw_measure", [&] { det_measure.detect(next_frame()); });
  report.time_case("subspace_single_scale_1_thread", [&] { det_one.detect(next_frame()); });
  report.time_case("subspace_pyramid", [&] { det_pyramid.detect(next_frame()); });
  report.time_case("fft_lower_bound", [&] { fftw.run(); });
  report.time_case("fft_lower_bound_fftw_measure", [&] { fftw_measure.run(); });
  OpenCvLowerBound ocv(kFrame, model.k + 1, o.threads);
  report.time_case("opencv_dft_lower_bound", [&] { ocv.run(); });
  report.time_case("brute_force_matchtemplate", [&] { brute.run(next_frame()); });
  report.add_ratio("brute_force_matchtemplate", "subspace_single_scale");
  report.add_ratio("subspace_single_scale", "fft_lower_bound");
  report.add_ratio("subspace_single_scale_fftw_measure", "fft_lower_bound_fftw_measure");
  report.add_ratio("subspace_pyramid", "subspace_single_scale");
  report.add_ratio("brute_force_matchtemplate", "subspace_single_scale_1_thread");
  report.add_ratio("opencv_dft_lower_bound", "fft_lower_bound");

  for (const auto& c : report.cases())
    report.add_figure(c.name + "_frames_per_s", 1000.0 / c.median_ms());
  add_rank_figures(report, frames, det_single, brute);
  report.add_figure("templates_L", model.templates);
  report.add_figure("k", model.k);
  report.add_figure("frame_width", kFrame.width);
  report.add_figure("frame_height", kFrame.height);
  report.add_figure("detector_threads", o.threads);
  report.add_figure("pyramid_levels", det_pyramid.levels());
  report.add_figure("setup_ms_single_scale_estimate", ms(t0, t1));
  report.add_figure("setup_ms_pyramid_estimate", ms(t1, t2));
  report.add_figure("setup_ms_single_scale_measure", ms(t3, t4));
  report.add_figure("peak_memory_mib", peak_memory_mib());
  report.add_figure("frames_synthetic", o.synthetic_frames ? 1 : 0);
  return report;
}

}  // namespace osr::eval
