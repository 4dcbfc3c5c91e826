#include "osr/vision/subspace_detector.hpp"

#include <fftw3.h>

#include <algorithm>
#include <barrier>
#include <cmath>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "osr/core/error.hpp"

namespace osr::vision {

namespace {

struct FftwFree {
  void operator()(void* p) const { fftwf_free(p); }
};
using FloatBuffer = std::unique_ptr<float[], FftwFree>;
using ComplexBuffer = std::unique_ptr<fftwf_complex[], FftwFree>;

FloatBuffer alloc_real(size_t n) {
  return FloatBuffer(static_cast<float*>(fftwf_malloc(sizeof(float) * std::max<size_t>(n, 1))));
}
ComplexBuffer alloc_complex(size_t n) {
  return ComplexBuffer(
      static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * std::max<size_t>(n, 1))));
}

struct PlanDeleter {
  void operator()(fftwf_plan_s* p) const { fftwf_destroy_plan(p); }
};
using Plan = std::unique_ptr<fftwf_plan_s, PlanDeleter>;

// FFTW's planner is not thread-safe; this makes it so for detectors built in parallel threads.
// It only switches a lock inside the library on, once per process.
void make_planner_thread_safe() {
  static std::once_flag once;
  std::call_once(once, [] { fftwf_make_planner_thread_safe(); });
}

}  // namespace

std::string DetectorOptions::validate() const {
  if (!(threshold >= 0 && threshold <= 1)) return "threshold must be in [0, 1]";
  if (scales.empty()) return "at least one scale";
  for (double s : scales)
    if (!(s > 0 && s <= 4)) return "scales must be in (0, 4]";
  if (!(nms_iou >= 0 && nms_iou <= 1)) return "nms_iou must be in [0, 1]";
  if (!(min_ncc >= 0 && min_ncc <= 1)) return "min_ncc must be in [0, 1]";
  if (!(min_patch_variance >= 0)) return "min_patch_variance must be ≥ 0";
  if (max_detections < 1) return "max_detections must be ≥ 1";
  if (threads < 1 || threads > 64) return "threads must be 1 … 64";
  return {};
}

int next_fft_size(int n) {
  for (int m = std::max(n, 1);; ++m) {
    int r = m;
    for (int f : {2, 3, 5, 7})
      while (r % f == 0) r /= f;
    if (r == 1) return m;
  }
}

double direct_score(const EigenModel& model, const cv::Mat& gray, int x, int y,
                    double min_patch_variance) {
  OSR_CHECK(gray.type() == CV_8UC1, "direct_score: the image must be 8-bit grayscale");
  OSR_CHECK(x >= 0 && y >= 0 && x + model.width <= gray.cols && y + model.height <= gray.rows,
            "direct_score: the template window must lie inside the image");
  const int n = model.pixels();
  std::vector<double> p(n);
  double mean = 0;
  for (int r = 0; r < model.height; ++r)
    for (int c = 0; c < model.width; ++c) {
      p[r * model.width + c] = gray.at<unsigned char>(y + r, x + c);
      mean += p[r * model.width + c];
    }
  mean /= n;
  double pp = 0;
  for (double& v : p) {
    v -= mean;
    pp += v * v;
  }
  if (pp <= min_patch_variance * n || pp <= 0) return 0.0;
  double num = 0;
  for (int i = 0; i <= model.k; ++i) {
    const float* u = model.eigen_image(i);
    double c = 0;
    for (int j = 0; j < n; ++j) c += u[j] * p[j];
    num += c * c;
  }
  return std::clamp(num / pp, 0.0, 1.0);
}

TemplateMatch nearest_template(const EigenModel& model, const cv::Mat& gray, int x, int y) {
  OSR_CHECK(gray.type() == CV_8UC1, "nearest_template: the image must be 8-bit grayscale");
  OSR_CHECK(x >= 0 && y >= 0 && x + model.width <= gray.cols && y + model.height <= gray.rows,
            "nearest_template: the template window must lie inside the image");
  const int n = model.pixels(), kk = model.k + 1;
  std::vector<float> p(n);
  double mean = 0;
  for (int r = 0; r < model.height; ++r) {
    const unsigned char* row = gray.ptr<unsigned char>(y + r) + x;
    for (int c = 0; c < model.width; ++c) mean += p[r * model.width + c] = row[c];
  }
  mean /= n;
  double pp = 0;
  for (float& v : p) {
    v = static_cast<float>(v - mean);
    pp += static_cast<double>(v) * v;
  }
  if (pp <= 0) return {};
  std::vector<double> a(kk);
  for (int i = 0; i < kk; ++i) {
    const float* u = model.eigen_image(i);
    double c = 0;
    for (int j = 0; j < n; ++j) c += static_cast<double>(u[j]) * p[j];
    a[i] = c / std::sqrt(pp);
  }
  // Rank by the cosine of a and c_l, not by aᵀc_l: the raw product favours templates that lie
  // well inside the subspace (large ‖c_l‖), so a training template itself could lose to another.
  TemplateMatch best;
  double best_cosine = -2;
  for (int l = 0; l < model.templates; ++l) {
    const float* c = model.template_coefficients.data() + static_cast<size_t>(l) * kk;
    double ncc = 0, cc = 0;
    for (int i = 0; i < kk; ++i) {
      ncc += a[i] * c[i];
      cc += static_cast<double>(c[i]) * c[i];
    }
    const double cosine = cc > 0 ? ncc / std::sqrt(cc) : -1;  // ‖a‖ is common to every l
    if (best.index < 0 || cosine > best_cosine) {
      best = {l, ncc};
      best_cosine = cosine;
    }
  }
  return best;
}

struct SubspaceDetector::Impl {
  struct Level {
    double scale_x = 1, scale_y = 1;  // level size / (transposed) frame size
    bool transposed = false;
    int width = 0, height = 0;    // level image
    int fft_w = 0, fft_h = 0;     // FFT size ≥ level image
    int out_w = 0, out_h = 0;     // valid positions
    cv::Mat image;                // CV_8UC1 height×width
    cv::Mat sum, sqsum;           // integral images, CV_64F
    FloatBuffer real_in;          // fft_h × fft_w
    ComplexBuffer spectrum;       // fft_h × (fft_w/2+1)
    ComplexBuffer eigen_spectra;  // (K+1) × fft_h × (fft_w/2+1): conj(F u_i) / (fft_w·fft_h)
    Plan forward;
    // The inverse in two passes so that only the rows holding valid positions are transformed
    // back: columns (c2c, all fft_w/2+1 of them, in place), then out_h rows (c2r).
    Plan inverse_columns, inverse_rows;
    cv::Mat score, dilated;  // CV_32F out_h × out_w
    size_t spectrum_size() const { return static_cast<size_t>(fft_h) * (fft_w / 2 + 1); }
  };
  struct Worker {
    ComplexBuffer product;  // largest spectrum
    FloatBuffer out;        // largest FFT
    cv::Mat accumulator;    // CV_32F, largest valid region (a view per level)
  };

  EigenModel model;
  cv::Size frame;
  DetectorOptions options;
  int workers_used = 1;
  std::vector<Level> levels;
  std::vector<Worker> workers;
  cv::Mat transposed_frame;

  Impl(const EigenModel& m, cv::Size frame_size, DetectorOptions o)
      : model(m), frame(frame_size), options(std::move(o)) {
    require_valid(options, "SubspaceDetector");
    require_valid(model, "SubspaceDetector: model");
    OSR_CHECK(frame.width > 0 && frame.height > 0, "SubspaceDetector: the frame size must be > 0");
    make_planner_thread_safe();
    // Re-centre the stored float eigen-images so that u_iᵀ1 = 0 holds in float too.
    const int n = model.pixels();
    for (int i = 0; i <= model.k; ++i) {
      float* u = model.basis.data() + static_cast<size_t>(i) * n;
      double mean = 0;
      for (int j = 0; j < n; ++j) mean += u[j];
      mean /= n;
      for (int j = 0; j < n; ++j) u[j] = static_cast<float>(u[j] - mean);
    }
    workers_used = std::min(options.threads, model.k + 1);
    for (int pass = 0; pass < (options.transposed_too ? 2 : 1); ++pass) {
      const bool transposed = pass == 1;
      const cv::Size base = transposed ? cv::Size(frame.height, frame.width) : frame;
      for (double s : options.scales) {
        Level lv;
        lv.transposed = transposed;
        lv.width = static_cast<int>(std::lround(base.width * s));
        lv.height = static_cast<int>(std::lround(base.height * s));
        if (lv.width < model.width || lv.height < model.height) continue;
        lv.scale_x = static_cast<double>(lv.width) / base.width;
        lv.scale_y = static_cast<double>(lv.height) / base.height;
        levels.push_back(std::move(lv));
      }
    }
    size_t max_spectrum = 1, max_real = 1;
    int max_out_w = 1, max_out_h = 1;
    for (Level& lv : levels) {
      lv.fft_w = next_fft_size(lv.width);
      lv.fft_h = next_fft_size(lv.height);
      lv.out_w = lv.width - model.width + 1;
      lv.out_h = lv.height - model.height + 1;
      max_spectrum = std::max(max_spectrum, lv.spectrum_size());
      max_real = std::max(max_real, static_cast<size_t>(lv.fft_w) * lv.fft_h);
      max_out_w = std::max(max_out_w, lv.out_w);
      max_out_h = std::max(max_out_h, lv.out_h);
    }
    workers.resize(workers_used);
    for (Worker& w : workers) {
      w.product = alloc_complex(max_spectrum);
      w.out = alloc_real(max_real);
      w.accumulator.create(max_out_h, max_out_w, CV_32F);
      // Touch every page now: a first touch costs microseconds per page, in the first frame.
      w.accumulator.setTo(0);
      std::fill(w.out.get(), w.out.get() + max_real, 0.0f);
      std::fill(&w.product[0][0], &w.product[0][0] + 2 * max_spectrum, 0.0f);
    }
    if (options.transposed_too)
      transposed_frame = cv::Mat::zeros(frame.width, frame.height, CV_8UC1);
    const unsigned flags = options.measure_plans ? FFTW_MEASURE : FFTW_ESTIMATE;
    for (Level& lv : levels) build_level(lv, flags);
  }

  void build_level(Level& lv, unsigned flags) {
    const size_t real_n = static_cast<size_t>(lv.fft_w) * lv.fft_h;
    const size_t spec_n = lv.spectrum_size();
    lv.image = cv::Mat::zeros(lv.height, lv.width, CV_8UC1);
    lv.sum = cv::Mat::zeros(lv.height + 1, lv.width + 1, CV_64F);
    lv.sqsum = cv::Mat::zeros(lv.height + 1, lv.width + 1, CV_64F);
    lv.score = cv::Mat::zeros(lv.out_h, lv.out_w, CV_32F);
    lv.dilated = cv::Mat::zeros(lv.out_h, lv.out_w, CV_32F);
    lv.real_in = alloc_real(real_n);
    lv.spectrum = alloc_complex(spec_n);
    lv.eigen_spectra = alloc_complex(spec_n * (model.k + 1));
    lv.forward.reset(
        fftwf_plan_dft_r2c_2d(lv.fft_h, lv.fft_w, lv.real_in.get(), lv.spectrum.get(), flags));
    const int n_rows = lv.fft_h, n_cols = lv.fft_w, half = lv.fft_w / 2 + 1;
    fftwf_complex* product = workers[0].product.get();
    lv.inverse_columns.reset(fftwf_plan_many_dft(1, &n_rows, half, product, nullptr, half, 1,
                                                 product, nullptr, half, 1, FFTW_BACKWARD, flags));
    lv.inverse_rows.reset(fftwf_plan_many_dft_c2r(1, &n_cols, lv.out_h, product, nullptr, 1, half,
                                                  workers[0].out.get(), nullptr, 1, lv.fft_w,
                                                  flags));
    OSR_CHECK(lv.forward && lv.inverse_columns && lv.inverse_rows,
              "SubspaceDetector: FFTW made no plan");
    const float norm = 1.0f / static_cast<float>(real_n);
    for (int i = 0; i <= model.k; ++i) {
      std::fill(lv.real_in.get(), lv.real_in.get() + real_n, 0.0f);
      const float* u = model.eigen_image(i);
      for (int r = 0; r < model.height; ++r)
        std::copy(u + r * model.width, u + (r + 1) * model.width,
                  lv.real_in.get() + static_cast<size_t>(r) * lv.fft_w);
      fftwf_execute(lv.forward.get());
      fftwf_complex* dst = lv.eigen_spectra.get() + spec_n * i;
      for (size_t j = 0; j < spec_n; ++j) {
        dst[j][0] = lv.spectrum[j][0] * norm;
        dst[j][1] = -lv.spectrum[j][1] * norm;  // conjugate: correlation, not convolution
      }
    }
    std::fill(lv.real_in.get(), lv.real_in.get() + real_n, 0.0f);
  }

  // Worker t: the correlations with u_t, u_{t+T}, …; Σ of their squares into its accumulator.
  void correlate(Level& lv, int t) {
    Worker& w = workers[t];
    const size_t spec_n = lv.spectrum_size();
    cv::Mat acc = w.accumulator(cv::Rect(0, 0, lv.out_w, lv.out_h));
    bool first = true;
    for (int i = t; i <= model.k; i += workers_used) {
      const fftwf_complex* a = lv.spectrum.get();
      const fftwf_complex* b = lv.eigen_spectra.get() + spec_n * i;
      fftwf_complex* p = w.product.get();
      for (size_t j = 0; j < spec_n; ++j) {
        const float ar = a[j][0], ai = a[j][1], br = b[j][0], bi = b[j][1];
        p[j][0] = ar * br - ai * bi;
        p[j][1] = ar * bi + ai * br;
      }
      fftwf_execute_dft(lv.inverse_columns.get(), p, p);
      fftwf_execute_dft_c2r(lv.inverse_rows.get(), p, w.out.get());
      for (int y = 0; y < lv.out_h; ++y) {
        const float* c = w.out.get() + static_cast<size_t>(y) * lv.fft_w;
        float* s = acc.ptr<float>(y);
        if (first)
          for (int x = 0; x < lv.out_w; ++x) s[x] = c[x] * c[x];
        else
          for (int x = 0; x < lv.out_w; ++x) s[x] += c[x] * c[x];
      }
      first = false;
    }
    if (first) acc.setTo(0);
  }

  // The frame's spectrum (worker 0) beside the integral images (worker 1, or 0 alone).
  void prepare(Level& lv, int t) {
    if (t == 0) {
      const double mean = cv::mean(lv.image)[0];
      // Subtracting the frame mean changes no correlation (each u_i is zero-mean) but keeps the
      // float FFT's round-off relative to the texture, not to the brightness.
      for (int y = 0; y < lv.height; ++y) {
        const unsigned char* src = lv.image.ptr<unsigned char>(y);
        float* dst = lv.real_in.get() + static_cast<size_t>(y) * lv.fft_w;
        for (int x = 0; x < lv.width; ++x) dst[x] = static_cast<float>(src[x] - mean);
      }
      fftwf_execute(lv.forward.get());
    }
    if (t == std::min(1, workers_used - 1))
      cv::integral(lv.image, lv.sum, lv.sqsum, CV_64F, CV_64F);
  }

  // R of Eq. 18 for rows y ≡ t (mod workers) of the valid region.
  void normalise_rows(Level& lv, int t) {
    const int n = model.pixels();
    const double min_pp = options.min_patch_variance * n;
    for (int y = t; y < lv.out_h; y += workers_used) {
      float* r = lv.score.ptr<float>(y);
      const double* top = lv.sum.ptr<double>(y);
      const double* bottom = lv.sum.ptr<double>(y + model.height);
      const double* top2 = lv.sqsum.ptr<double>(y);
      const double* bottom2 = lv.sqsum.ptr<double>(y + model.height);
      const int w = model.width;
      for (int x = 0; x < lv.out_w; ++x) {
        double num = workers[0].accumulator.ptr<float>(y)[x];
        for (int k = 1; k < workers_used; ++k) num += workers[k].accumulator.ptr<float>(y)[x];
        const double s1 = bottom[x + w] - bottom[x] - top[x + w] + top[x];
        const double s2 = bottom2[x + w] - bottom2[x] - top2[x + w] + top2[x];
        const double pp = s2 - s1 * s1 / n;
        r[x] = pp > min_pp && pp > 0 ? static_cast<float>(std::clamp(num / pp, 0.0, 1.0)) : 0.0f;
      }
    }
  }

  // One thread per worker for the whole level: prepare, correlate, normalise, with a barrier
  // between the phases (one thread start per level, not per phase).
  void score_level(Level& lv) {
    std::barrier sync(workers_used);
    auto work = [this, &lv, &sync](int t) {
      prepare(lv, t);
      sync.arrive_and_wait();
      correlate(lv, t);
      sync.arrive_and_wait();
      normalise_rows(lv, t);
    };
    std::vector<std::thread> threads;
    threads.reserve(workers_used - 1);
    for (int t = 1; t < workers_used; ++t) threads.emplace_back(work, t);
    work(0);
    for (auto& th : threads) th.join();
  }

  void candidates(Level& lv, std::vector<Detection>& out) {
    double max_r = 0;
    cv::minMaxLoc(lv.score, nullptr, &max_r);
    if (max_r < options.threshold) return;
    // Local maxima within about half the template (ALGORITHMS.md §3.3).
    const cv::Mat kernel = cv::Mat::ones((model.height / 2) | 1, (model.width / 2) | 1, CV_8U);
    cv::dilate(lv.score, lv.dilated, kernel);
    const float th = static_cast<float>(options.threshold);
    for (int y = 0; y < lv.out_h; ++y) {
      const float* r = lv.score.ptr<float>(y);
      const float* d = lv.dilated.ptr<float>(y);
      for (int x = 0; x < lv.out_w; ++x) {
        if (r[x] < th || r[x] < d[x]) continue;
        Detection det;
        det.score = r[x];
        det.transposed = lv.transposed;
        det.scale = 0.5 * (lv.scale_x + lv.scale_y);
        const TemplateMatch match = nearest_template(model, lv.image, x, y);
        if (match.index < 0 || match.ncc < options.min_ncc) continue;
        det.template_index = match.index;
        det.ncc = match.ncc;
        cv::Rect2d object(0, 0, model.width, model.height);
        if (det.template_index >= 0) {
          const float* b =
              model.template_boxes.data() + 4 * static_cast<size_t>(det.template_index);
          object = cv::Rect2d(b[0], b[1], b[2], b[3]);
        }
        // Level pixels → frame pixels (and back across the transpose).
        auto to_frame = [&](const cv::Rect2d& in_level) {
          const cv::Rect2d f(in_level.x / lv.scale_x, in_level.y / lv.scale_y,
                             in_level.width / lv.scale_x, in_level.height / lv.scale_y);
          return lv.transposed ? cv::Rect2d(f.y, f.x, f.height, f.width) : f;
        };
        det.window = to_frame(cv::Rect2d(x, y, model.width, model.height));
        det.box = to_frame(cv::Rect2d(x + object.x, y + object.y, object.width, object.height));
        out.push_back(det);
      }
    }
  }

  std::vector<Detection> detect(const cv::Mat& gray) {
    OSR_CHECK(gray.type() == CV_8UC1 && gray.size() == frame,
              "SubspaceDetector::detect: an 8-bit grayscale frame of the detector's size");
    std::vector<Detection> found;
    if (options.transposed_too) cv::transpose(gray, transposed_frame);
    for (Level& lv : levels) {
      const cv::Mat& base = lv.transposed ? transposed_frame : gray;
      if (lv.width == base.cols && lv.height == base.rows)
        base.copyTo(lv.image);
      else
        cv::resize(base, lv.image, lv.image.size(), 0, 0, cv::INTER_AREA);
      score_level(lv);
      candidates(lv, found);
    }
    return non_maximum_suppression(std::move(found), options.nms_iou, options.max_detections);
  }
};

SubspaceDetector::SubspaceDetector(const EigenModel& model, cv::Size frame_size,
                                   DetectorOptions options)
    : impl_(std::make_unique<Impl>(model, frame_size, std::move(options))) {}
SubspaceDetector::~SubspaceDetector() = default;
SubspaceDetector::SubspaceDetector(SubspaceDetector&&) noexcept = default;
SubspaceDetector& SubspaceDetector::operator=(SubspaceDetector&&) noexcept = default;

std::vector<Detection> SubspaceDetector::detect(const cv::Mat& gray) { return impl_->detect(gray); }
int SubspaceDetector::levels() const { return static_cast<int>(impl_->levels.size()); }
double SubspaceDetector::level_scale(int level) const {
  const auto& lv = impl_->levels.at(level);
  return 0.5 * (lv.scale_x + lv.scale_y);
}
bool SubspaceDetector::level_transposed(int level) const {
  return impl_->levels.at(level).transposed;
}
const cv::Mat& SubspaceDetector::score_map(int level) const {
  return impl_->levels.at(level).score;
}
const cv::Mat& SubspaceDetector::level_image(int level) const {
  return impl_->levels.at(level).image;
}
cv::Size SubspaceDetector::frame_size() const { return impl_->frame; }
const DetectorOptions& SubspaceDetector::options() const { return impl_->options; }

size_t detector_memory_bytes(const EigenModel& model, cv::Size frame, const DetectorOptions& o) {
  require_valid(o, "detector_memory_bytes");
  size_t total = 0, largest_spectrum = 0, largest_real = 0;
  for (int pass = 0; pass < (o.transposed_too ? 2 : 1); ++pass) {
    const cv::Size base = pass == 1 ? cv::Size(frame.height, frame.width) : frame;
    for (double s : o.scales) {
      const int w = static_cast<int>(std::lround(base.width * s));
      const int h = static_cast<int>(std::lround(base.height * s));
      if (w < model.width || h < model.height) continue;
      const size_t fw = next_fft_size(w), fh = next_fft_size(h);
      const size_t spec = fh * (fw / 2 + 1) * sizeof(fftwf_complex);
      const size_t real = fw * fh * sizeof(float);
      // Spectra of u_0 … u_K and of the frame, the FFT input, level image, two integral images,
      // score and dilated maps.
      total += spec * (model.k + 2) + real + static_cast<size_t>(w) * h * (1 + 2 * 8 + 2 * 4);
      largest_spectrum = std::max(largest_spectrum, spec);
      largest_real = std::max(largest_real, real);
    }
  }
  const size_t workers = static_cast<size_t>(std::min(o.threads, model.k + 1));
  return total + workers * (largest_spectrum + 2 * largest_real);
}

cv::Point2d box_centre(const cv::Rect2d& box) {
  return {box.x + box.width / 2, box.y + box.height / 2};
}

double intersection_over_union(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

std::vector<size_t> greedy_suppression(const std::vector<cv::Rect2d>& boxes_strongest_first,
                                       double iou, int max_keep,
                                       const std::function<bool(size_t, size_t)>& distinct) {
  std::vector<size_t> kept;
  for (size_t i = 0; i < boxes_strongest_first.size(); ++i) {
    if (static_cast<int>(kept.size()) >= max_keep) break;
    const bool suppressed = std::any_of(kept.begin(), kept.end(), [&](size_t k) {
      return !(distinct && distinct(i, k)) &&
             intersection_over_union(boxes_strongest_first[i], boxes_strongest_first[k]) > iou;
    });
    if (!suppressed) kept.push_back(i);
  }
  return kept;
}

std::vector<Detection> non_maximum_suppression(std::vector<Detection> detections, double iou,
                                               int max_keep) {
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  std::vector<cv::Rect2d> boxes;
  for (const Detection& d : detections) boxes.push_back(d.box);
  std::vector<Detection> kept;
  for (size_t i : greedy_suppression(boxes, iou, max_keep)) kept.push_back(detections[i]);
  return kept;
}

std::optional<size_t> select_target(const std::vector<Detection>& detections, cv::Size image) {
  std::optional<size_t> best;
  double best_d2 = 0;
  const double bx = image.width / 2.0, by = image.height - 1.0;
  for (size_t i = 0; i < detections.size(); ++i) {
    const cv::Rect2d& b = detections[i].box;
    const double dx = b.x + b.width / 2 - bx, dy = b.y + b.height / 2 - by;
    const double d2 = dx * dx + dy * dy;
    if (!best || d2 < best_d2 || (d2 == best_d2 && detections[i].score > detections[*best].score)) {
      best = i;
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace osr::vision
