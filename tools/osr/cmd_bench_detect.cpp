// osr bench detect: the eigenspace detector beside brute-force matchTemplate and the FFT lower
// bound, on the same 640×480 frames, in one run (issue 5).

#include <fftw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <thread>

#include "commands.hpp"
#include "osr/app/bench_harness.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"
#include "osr/vision/subspace_detector.hpp"
#include "osr/vision/synthetic_bottles.hpp"
#include "template_sources.hpp"

namespace osr::tools {
namespace {

struct BenchDetectOptions {
  std::string templates_dir;
  std::string photos_dir;
  std::string save_frames;
  int frames = 3;
  int k = 20;
  int threads = 2;
  int runs = 7;
  bool json = false;
};

const cv::Size kFrame(640, 480);

std::vector<cv::Mat> bench_frames(const BenchDetectOptions& o, const std::vector<cv::Mat>& tpl) {
  std::vector<cv::Mat> frames;
  if (!o.photos_dir.empty()) {
    for (const auto& f : io::list_image_files(o.photos_dir)) {
      cv::Mat g = io::read_gray_image(f), r;
      cv::resize(g, r, kFrame, 0, 0, cv::INTER_LINEAR);
      frames.push_back(r);
      if (static_cast<int>(frames.size()) == o.frames) break;
    }
    return frames;
  }
  std::mt19937_64 rng(42);
  for (int i = 0; i < o.frames; ++i) {
    cv::Mat f = vision::synthetic_ground(kFrame, rng);
    vision::paste_template(f, tpl[(7 * i) % tpl.size()], {60 + 40 * i, 300}, 1.0, false);
    vision::paste_template(f, tpl[(7 * i + 100) % tpl.size()], {380, 40 + 20 * i}, 1.3, false);
    vision::paste_template(f, tpl[(7 * i + 200) % tpl.size()], {250, 120}, 0.8, false);
    frames.push_back(f);
  }
  return frames;
}

// (c): one forward and K+1 inverse single-precision FFTW transforms of the frame size, the
// inverses spread over the threads as the detector spreads them.
class FftwLowerBound {
 public:
  FftwLowerBound(cv::Size size, int transforms, int threads, unsigned flags)
      : size_(size), transforms_(transforms), threads_(threads) {
    const size_t real_n = static_cast<size_t>(size.width) * size.height;
    spec_n_ = static_cast<size_t>(size.height) * (size.width / 2 + 1);
    in_ = static_cast<float*>(fftwf_malloc(sizeof(float) * real_n));
    spec_ = static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * spec_n_));
    for (int t = 0; t < threads; ++t) {
      scratch_.push_back(
          static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * spec_n_)));
      out_.push_back(static_cast<float*>(fftwf_malloc(sizeof(float) * real_n)));
    }
    forward_ = fftwf_plan_dft_r2c_2d(size.height, size.width, in_, spec_, flags);
    inverse_ = fftwf_plan_dft_c2r_2d(size.height, size.width, scratch_[0], out_[0], flags);
    std::fill(in_, in_ + real_n, 1.0f);
  }
  ~FftwLowerBound() {
    fftwf_destroy_plan(forward_);
    fftwf_destroy_plan(inverse_);
    fftwf_free(in_);
    fftwf_free(spec_);
    for (auto* p : scratch_) fftwf_free(p);
    for (auto* p : out_) fftwf_free(p);
  }
  FftwLowerBound(const FftwLowerBound&) = delete;
  FftwLowerBound& operator=(const FftwLowerBound&) = delete;

  void run() {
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

 private:
  cv::Size size_;
  int transforms_, threads_;
  size_t spec_n_ = 0;
  float* in_ = nullptr;
  fftwf_complex* spec_ = nullptr;
  std::vector<fftwf_complex*> scratch_;
  std::vector<float*> out_;
  fftwf_plan forward_ = nullptr, inverse_ = nullptr;
};

// The same work with OpenCV's dft (CCS-packed real transforms), for the choice of FFT library.
class OpenCvLowerBound {
 public:
  OpenCvLowerBound(cv::Size size, int transforms, int threads)
      : transforms_(transforms), threads_(threads), in_(size, CV_32F, cv::Scalar(1)) {
    cv::dft(in_, spec_);
    for (int t = 0; t < threads; ++t) out_.emplace_back(size, CV_32F);
  }
  void run() {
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

 private:
  int transforms_, threads_;
  cv::Mat in_, spec_;
  std::vector<cv::Mat> out_;
};

// Spearman's rank correlation of two equally long samples (average ranks for ties).
double rank_correlation(const std::vector<float>& a, const std::vector<float>& b) {
  auto ranks = [](const std::vector<float>& v) {
    std::vector<size_t> idx(v.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
    std::vector<double> r(v.size());
    for (size_t i = 0; i < idx.size();) {
      size_t j = i;
      while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
      for (size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * (i + j);
      i = j + 1;
    }
    return r;
  };
  const auto ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / n;
  const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

void run(const BenchDetectOptions& o) {
  const std::vector<cv::Mat> templates = o.templates_dir.empty()
                                             ? vision::synthetic_template_set(12, 36)
                                             : templates_from_folder(o.templates_dir);
  vision::TrainingOptions t;
  t.k = o.k;
  const auto trained = vision::train_eigen_model(templates, t);
  if (!trained.model) throw io::InputError("templates", "", trained.error);
  const vision::EigenModel& model = *trained.model;
  std::vector<cv::Mat> tpl;  // at the model's size, for matchTemplate
  for (const auto& m : templates) {
    cv::Mat r;
    cv::resize(m, r, cv::Size(model.width, model.height), 0, 0, cv::INTER_AREA);
    tpl.push_back(r);
  }
  const std::vector<cv::Mat> frames = bench_frames(o, templates);
  if (frames.empty()) throw io::InputError(o.photos_dir, "", "no frames");
  if (!o.save_frames.empty())
    for (size_t i = 0; i < frames.size(); ++i)
      io::write_image(frames[i], o.save_frames + "/frame" + std::to_string(i) + ".png");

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

  app::BenchOptions bo;
  bo.runs = o.runs;
  app::BenchReport report("detect", bo);
  size_t frame_i = 0;
  auto next_frame = [&]() -> const cv::Mat& { return frames[frame_i++ % frames.size()]; };
  report.time_case("subspace_single_scale", [&] { det_single.detect(next_frame()); });
  report.time_case("subspace_single_scale_fftw_measure", [&] { det_measure.detect(next_frame()); });
  report.time_case("subspace_single_scale_1_thread", [&] { det_one.detect(next_frame()); });
  report.time_case("subspace_pyramid", [&] { det_pyramid.detect(next_frame()); });
  report.time_case("fft_lower_bound", [&] { fftw.run(); });
  report.time_case("fft_lower_bound_fftw_measure", [&] { fftw_measure.run(); });
  OpenCvLowerBound ocv(kFrame, model.k + 1, o.threads);
  report.time_case("opencv_dft_lower_bound", [&] { ocv.run(); });
  cv::Mat ncc, best;
  auto brute = [&](const cv::Mat& frame) {
    best.create(frame.rows - model.height + 1, frame.cols - model.width + 1, CV_32F);
    best.setTo(-1);
    for (const cv::Mat& m : tpl) {
      cv::matchTemplate(frame, m, ncc, cv::TM_CCOEFF_NORMED);
      cv::max(best, ncc, best);
    }
  };
  report.time_case("brute_force_matchtemplate", [&] { brute(next_frame()); });
  report.add_ratio("brute_force_matchtemplate", "subspace_single_scale");
  report.add_ratio("subspace_single_scale", "fft_lower_bound");
  report.add_ratio("subspace_single_scale_fftw_measure", "fft_lower_bound_fftw_measure");
  report.add_ratio("subspace_pyramid", "subspace_single_scale");
  report.add_ratio("brute_force_matchtemplate", "subspace_single_scale_1_thread");
  report.add_ratio("opencv_dft_lower_bound", "fft_lower_bound");

  // How well R agrees with the brute force's max NCC, at every valid position of every frame
  // (mostly ground texture) and near the bottles (max NCC ≥ 0.5); means over the frames.
  double rank_all = 0, rank_near = 0;
  size_t near_positions = 0, positions = 0;
  for (const cv::Mat& frame : frames) {
    brute(frame);
    det_single.detect(frame);
    const cv::Mat& r = det_single.score_map(0);
    std::vector<float> rv(r.begin<float>(), r.end<float>());
    std::vector<float> nv(best.begin<float>(), best.end<float>());
    std::vector<float> rv_near, nv_near;
    for (size_t i = 0; i < nv.size(); ++i)
      if (nv[i] >= 0.5f) {
        rv_near.push_back(rv[i]);
        nv_near.push_back(nv[i]);
      }
    rank_all += rank_correlation(rv, nv) / frames.size();
    rank_near += rank_correlation(rv_near, nv_near) / frames.size();
    near_positions += rv_near.size();
    positions += rv.size();
  }
  for (const auto& c : report.cases())
    report.add_figure(c.name + "_frames_per_s", 1000.0 / c.median_ms());
  report.add_figure("rank_correlation_R_vs_max_ncc", rank_all);
  report.add_figure("rank_correlation_R_vs_max_ncc_where_ncc_ge_0.5", rank_near);
  report.add_figure("positions_where_ncc_ge_0.5", static_cast<double>(near_positions));
  report.add_figure("positions", static_cast<double>(positions));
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
  report.add_figure("frames_synthetic", o.photos_dir.empty() ? 1 : 0);
  if (o.json)
    std::printf("%s\n", report.to_json().dump(2).c_str());
  else
    std::printf("%s", report.to_text().c_str());
}

}  // namespace

void add_bench_detect_command(CLI::App& bench) {
  auto o = std::make_shared<BenchDetectOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "detect", "Eigenspace detector vs brute-force matchTemplate vs the FFT lower bound");
  cmd->add_option("--templates", o->templates_dir,
                  "template folder (default: the built-in 12 × 36 synthetic set)");
  cmd->add_option("--photos", o->photos_dir, "use these photos, resized to 640×480, as frames");
  cmd->add_option("--save-frames", o->save_frames, "write the frames as PNGs into this folder");
  cmd->add_option("--frames", o->frames, "frames to cycle through")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--k", o->k, "K")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--threads", o->threads, "detector threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--runs", o->runs, "timed runs per case")
      ->check(CLI::Range(3, 1000))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
